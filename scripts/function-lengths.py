#!/usr/bin/env python3
"""Lists the functions of C++ sources longer than a bound (issue 18: none in src/ over 80 lines).

    scripts/function-lengths.py [--max 80] [DIR_OR_FILE ...]   (default: src)

A function is a brace block whose head (the text since the previous ';', '{' or '}') has a
parameter list and is not a control statement, outside any other function body; member
functions defined in class bodies count, lambdas count as part of their function. Comments, string
literals and preprocessor lines are ignored. Prints `lines file:line head` for each one over --max, longest first,
and exits 1 when there is one. Python 3 standard library only.
"""
import argparse
import os
import re
import sys

CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|do|else|try|return|namespace|struct|class|union|enum|extern)\b")


def strip(text):
    """Comments and string/char literals replaced by spaces (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = ")" + m.group(1) + '"'
            j = text.find(end, i)
            j = n if j < 0 else j + len(end)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    text = strip(open(path, encoding="utf-8", errors="replace").read())
    # preprocessor lines (with their continuations) blanked
    text = re.sub(r"(?m)^[ \t]*#(?:[^\n]*\\\n)*[^\n]*", lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)
    stack = []  # per open brace: (is_function, start_line, head)
    head_start = 0
    line = 1
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c in ";":
            head_start = i + 1
        elif c == "{":
            head = " ".join(text[head_start:i].split())
            inside = any(f for f, _, _ in stack)
            is_fn = (not inside and ")" in head and not CONTROL.match(head) and "=" not in head.split("(")[0])
            stack.append((is_fn, line, head))
            head_start = i + 1
        elif c == "}":
            if stack:
                is_fn, start, head = stack.pop()
                if is_fn:
                    yield line - start + 1, start, head
            head_start = i + 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="*", default=["src"])
    ap.add_argument("--max", type=int, default=80)
    a = ap.parse_args()
    files = []
    for p in a.paths:
        if os.path.isdir(p):
            for root, _, names in os.walk(p):
                files += [os.path.join(root, f) for f in names if f.endswith((".cpp", ".hpp", ".h"))]
        else:
            files.append(p)
    long = []
    for f in sorted(files):
        for n, start, head in functions(f):
            if n > a.max:
                long.append((n, f, start, head))
    for n, f, start, head in sorted(long, reverse=True):
        print("%4d %s:%d %s" % (n, f, start, head[:100]))
    return 1 if long else 0


if __name__ == "__main__":
    sys.exit(main())
