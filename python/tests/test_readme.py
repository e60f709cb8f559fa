"""The example of python/README.md runs and prints what its comments say."""

import contextlib
import io
import re

from conftest import REPO


def test_readme_example():
    text = (REPO / "python/README.md").read_text()
    example = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    assert len(example.strip().splitlines()) <= 10
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(example, "README.md", "exec"), {})
    rnea_error, crba_error, shape = out.getvalue().splitlines()
    assert float(rnea_error) < 1e-12 and float(crba_error) < 1e-12
    assert shape == "(4096, 18)"
