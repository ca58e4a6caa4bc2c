#!/usr/bin/env python3
"""Fills unfinished messages of a Qt Linguist .ts file from a table.

usage: scripts/fill_translations.py translations/classmate_zh_CN.ts TABLE.tsv
TABLE.tsv: one "source<TAB>translation" per line, as they appear in the .ts
(XML-escaped). Messages not in the table stay unfinished; the file is
rewritten atomically. For the lead's own additions between translation
rounds; lupdate stays the tool that finds the strings.
"""
import os
import re
import sys
import tempfile


def main() -> int:
    ts_path, table_path = sys.argv[1], sys.argv[2]
    table = {}
    with open(table_path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if line and not line.startswith("#"):
                source, translation = line.split("\t", 1)
                table[source] = translation
    with open(ts_path, encoding="utf-8") as f:
        text = f.read()
    filled = 0

    def fill(m: "re.Match[str]") -> str:
        nonlocal filled
        if m.group(2) not in table:
            return m.group(0)
        filled += 1
        return f"{m.group(1)}<translation>{table[m.group(2)]}</translation>"

    pattern = re.compile(r'(<source>([^<]*)</source>\s*)<translation type="unfinished"></translation>')
    text = pattern.sub(fill, text)
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(ts_path)))
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, ts_path)
    unfinished = text.count('type="unfinished"')
    print(f"{filled} filled, {unfinished} still unfinished")
    return 0


if __name__ == "__main__":
    sys.exit(main())
