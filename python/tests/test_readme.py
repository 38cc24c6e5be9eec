# The README's NumPy example runs as printed (its asserts are part of it).
import os
import re

from conftest import REPO


def test_readme_example_runs(tmp_path, capsys):
    text = (REPO / "README.md").read_text()
    section = text[text.index("## Python: `import fcstudy`"):]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        exec(compile(code, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    assert (tmp_path / "two.grasps").exists()
    assert "'ns'" in capsys.readouterr().out
