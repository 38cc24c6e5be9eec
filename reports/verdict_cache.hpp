// The on-disk cache of exact verdicts (the slow part of the study: one
// hull_exact call per triple). One file per contact set, named after its key
// (object, mu, seed, n, checksum of the exact contacts), holding a text
// header that restates the key, the number of triples and of force-closure
// triples and a checksum of the verdict bits, then the bits themselves:
//
//   fcstudy verdict cache v1
//   reference hull-exact
//   object a-circle
//   mu 1120/6351
//   seed 1
//   n 200
//   contacts 8c0f3e5a1d2b4c6e
//   triples 1313400
//   force_closure 538395
//   bits 0a1b2c3d4e5f6071
//   end
//   <ceil(triples / 8) bytes: triple t is bit t % 8 of byte t / 8>
//
// Triples are numbered in lexicographic order of (i, j, k), i < j < k.
// A file is trusted only if every header line matches the key, the sizes
// agree, the unused bits of the last byte are zero, the popcount equals
// force_closure and the checksum of the bits matches; anything else is a
// reason to rebuild, never a verdict. Writes go to a temporary file in the
// same directory that is then renamed over the final name (atomic on POSIX),
// so a reader sees either the old file or the complete new one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "corpus/grasp.hpp"

namespace fc {

// FNV-1a, 64 bits: not cryptographic, enough to catch corruption.
std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t h = 0xcbf29ce484222325ULL);

// A checksum of the exact text (format_rational) of every number of every
// contact, in order, so two contact sets share it only if they are equal.
std::uint64_t contact_checksum(const std::vector<Contact>& contacts);

struct VerdictKey {
  std::string reference = "hull-exact";
  std::string object;  // no whitespace
  std::string mu;      // canonical p/q text (mpq_class::get_str())
  std::uint64_t seed = 0;
  int n = 0;
  std::uint64_t contacts = 0;  // contact_checksum
  // How many verdicts the file holds: 0 means one per triple of the n
  // contacts, C(n, 3), in triple_index order; otherwise that many, in an
  // order the caller fixes (the 3D study's seeded random triples, whose
  // list the caller folds into `contacts`).
  std::uint64_t triples = 0;

  std::uint64_t verdict_count() const;

  // A file name that differs whenever the key does (object and mu sanitised
  // to [A-Za-z0-9._-], the contact checksum in hex).
  std::string file_name() const;
};

enum class CacheLoadStatus { Loaded, Missing, Invalid };

struct CacheLoad {
  CacheLoadStatus status = CacheLoadStatus::Missing;
  std::string reason;  // why an Invalid file was refused
};

// Reads `path` into `verdicts` (one 0/1 byte per triple; key.verdict_count() of them)
// if and only if it is a valid file for `key`; otherwise leaves `verdicts`
// empty and says why.
CacheLoad load_verdicts(const std::string& path, const VerdictKey& key, std::vector<std::uint8_t>& verdicts);

// Writes the file atomically; throws std::runtime_error on an I/O failure and
// std::invalid_argument if verdicts.size() != key.verdict_count() or a key field
// holds whitespace.
void store_verdicts(const std::string& path, const VerdictKey& key, const std::vector<std::uint8_t>& verdicts);

// The file's whole content, as store_verdicts writes it (tests corrupt it).
std::string encode_verdicts(const VerdictKey& key, const std::vector<std::uint8_t>& verdicts);

}  // namespace fc
