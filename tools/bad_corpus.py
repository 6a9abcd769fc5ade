"""The writer shared by tools/make_bad_inputs.py and tools/make_bad_studies.py: a bad-input
corpus is a set of files, each with the location (file:line) its error must name and a message
fragment, written with an expected.tsv that the corpus tests read. The expected line is found
independently of gaitapp: the line of the `blame` text (its `occurrence`-th match) in the file,
or a line number given directly."""
import os


def sub(text, *pairs):
    """Applies (old, new) substitutions; each old text must occur exactly once."""
    for old, new in pairs:
        n = text.count(old)
        assert n == 1, f"{old!r} occurs {n} times"
        text = text.replace(old, new)
    return text


def blame_line(content, blame, occurrence):
    """1-based line of the occurrence-th match of blame in content (text or bytes)."""
    if isinstance(blame, int):
        return blame
    text = content.decode("latin-1") if isinstance(content, bytes) else content
    pos = -1
    for _ in range(occurrence):
        pos = text.index(blame, pos + 1)
    return text.count("\n", 0, pos) + 1


class Corpus:
    """name -> (content (text or bytes), blame text or line number, occurrence, fragment)."""

    def __init__(self):
        self.cases = {}

    def case(self, name, content, blame, fragment, occurrence=1):
        assert name not in self.cases, name
        self.cases[name] = (content, blame, occurrence, fragment)

    def write(self, out):
        """Writes every case and expected.tsv into the folder out."""
        os.makedirs(out, exist_ok=True)
        rows = ["# file\tlocation (file:line)\texpected message fragment"]
        for name, (content, blame, occurrence, fragment) in sorted(self.cases.items()):
            mode = "wb" if isinstance(content, bytes) else "w"
            with open(os.path.join(out, name), mode) as f:
                f.write(content)
            rows.append(f"{name}\t{name}:{blame_line(content, blame, occurrence)}\t{fragment}")
        with open(os.path.join(out, "expected.tsv"), "w") as f:
            f.write("\n".join(rows) + "\n")
        print(f"wrote {len(self.cases)} cases to {out}")
