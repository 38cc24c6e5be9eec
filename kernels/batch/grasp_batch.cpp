#include "kernels/batch/grasp_batch.hpp"

#include <cmath>

namespace fc {

void GraspBatchStorage::push_back(const std::array<std::array<double, 5>, 3>& contacts) {
  for (int c = 0; c < 3; ++c) {
    x_[c].push_back(contacts[c][0]);
    y_[c].push_back(contacts[c][1]);
    nx_[c].push_back(contacts[c][2]);
    ny_[c].push_back(contacts[c][3]);
    mu_[c].push_back(contacts[c][4]);
  }
}

void GraspBatchStorage::push_back(const Grasp& g) {
  std::array<std::array<double, 5>, 3> v{};
  for (int c = 0; c < 3; ++c) {
    const Contact& k = g.contacts[c];
    const mpq_class* q[5] = {&k.x, &k.y, &k.nx, &k.ny, &k.mu};
    for (int j = 0; j < 5; ++j) exact_double(*q[j], v[c][j]);
  }
  push_back(v);
}

void GraspBatchStorage::clear() {
  for (auto* a : {&x_, &y_, &nx_, &ny_, &mu_})
    for (auto& v : *a) v.clear();
}

void GraspBatchStorage::reserve(std::size_t n) {
  for (auto* a : {&x_, &y_, &nx_, &ny_, &mu_})
    for (auto& v : *a) v.reserve(n);
}

GraspBatch GraspBatchStorage::view() const {
  GraspBatch b;
  b.size = size();
  for (int c = 0; c < 3; ++c) {
    b.x[c] = x_[c].data();
    b.y[c] = y_[c].data();
    b.nx[c] = nx_[c].data();
    b.ny[c] = ny_[c].data();
    b.mu[c] = mu_[c].data();
  }
  return b;
}

bool exact_double(const mpq_class& q, double& out) {
  // A double's denominator is a power of two; most corpus rationals fail
  // here before any conversion.
  const mpz_class& den = q.get_den();
  if (mpz_scan1(den.get_mpz_t(), 0) + 1 != mpz_sizeinbase(den.get_mpz_t(), 2)) return false;
  const double d = q.get_d();  // truncates: equal to q iff q is a double
  if (!std::isfinite(d)) return false;
  if (mpq_class(d) != q) return false;
  out = d;
  return true;
}

bool exactly_doubles(const Grasp& g) {
  if (g.many) return false;
  double d;
  for (const Contact& k : g.contacts) {
    if (k.form != Contact::Form::Normal) return false;
    for (const mpq_class* q : {&k.x, &k.y, &k.nx, &k.ny, &k.mu})
      if (!exact_double(*q, d)) return false;
  }
  return true;
}

void lane_grasp(const GraspBatch& b, std::size_t i, Grasp& out) {
  out.many.reset();
  out.expected.reset();
  for (int c = 0; c < 3; ++c) {
    Contact& k = out.contacts[c];
    k.form = Contact::Form::Normal;
    // mpq_set_d is exact for finite doubles.
    mpq_set_d(k.x.get_mpq_t(), b.x[c][i]);
    mpq_set_d(k.y.get_mpq_t(), b.y[c][i]);
    mpq_set_d(k.nx.get_mpq_t(), b.nx[c][i]);
    mpq_set_d(k.ny.get_mpq_t(), b.ny[c][i]);
    mpq_set_d(k.mu.get_mpq_t(), b.mu[c][i]);
  }
}

}  // namespace fc
