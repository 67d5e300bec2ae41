#!/usr/bin/env python3
"""Writes fuzz/case_reader.dict, the libFuzzer dictionary of case_reader_fuzzer, from the case-file
schema (src/seiche/io/case_schema.cpp): its tables, keys and string choices, then TOML punctuation
and edge values. Run from the repository root after the schema changes: python3 fuzz/make_dict.py"""
import re
from pathlib import Path

root = Path(__file__).resolve().parent.parent
src = (root / "src/seiche/io/case_schema.cpp").read_text()
keys = re.findall(r'key\("([a-z_.]+(?:\[\][a-z_.]*)*)"', src)
choices = sorted(set(re.findall(r'"([a-z_+\-]+)"', " ".join(
    re.findall(r'\{("[a-z_+\-]+"(?:, "[a-z_+\-]+")*)\}', src)))))
arrays = {k for k in keys if f'key("{k}", VT::TableArray' in src}

tables, leaves = set(), set()
for k in keys:
    leaves.add(k.replace("[]", "").split(".")[-1])
    if k in arrays:
        tables.add(f"[[{k}]]")
        continue
    t = k.rsplit(".", 1)[0]
    if "[]" in t:
        arr, rest = t.split("[]", 1)
        if rest.lstrip("."):
            tables.add(f"[{arr}.{rest.lstrip('.')}]")
    elif "." in k:
        tables.add(f"[{t}]")


def esc(s):
    return "".join(c if 32 <= ord(c) < 127 and c not in '\\"' else
                   ("\\" + c if c in '\\"' else f"\\x{ord(c):02x}") for c in s)


extra = ["=", "[", "]", "[[", "]]", "{", "}", ",", ".", '"', "'", '"""', "'''", "#", "\n", "true", "false",
         "inf", "-inf", "nan", "+nan", "1e300", "-1e300", "1e-320", "0.0", "-0.0", "4294967297", "2147483648",
         "9223372036854775807", "-9223372036854775808", "0x7fffffff", "0o777", "0b1", "1979-05-27T07:32:00Z",
         "[0.0, 0.0]", "[0.0, 0.0, 0.0]", '"x"', '"y"', '"z"', '"sin(x)*cos(y)"', "\x00",
         # quoted keys that look like the reader's own paths ("geometry[2].min"), with odd indices
         '"geometry[', '"probes.level[', '"probes.pressure[', ']"', "[0]", "[18446744073709551616]", "[-1]", '.min"']
out = ["# libFuzzer dictionary for case_reader_fuzzer: the case-file schema's tables, keys and choices",
       "# (src/seiche/io/case_schema.cpp; `seiche doc case-reference`), and TOML punctuation and edge values.",
       "# Written by fuzz/make_dict.py: rerun it when the schema changes (docs/fuzzing.md)."]
out += [f'table_{i}="{esc(t)}"' for i, t in enumerate(sorted(tables))]
out += [f'key_{i}="{esc(k)} = "' for i, k in enumerate(sorted(leaves))]
out += [f'choice_{i}="{esc(chr(34) + c + chr(34))}"' for i, c in enumerate(choices)]
out += [f'punct_{i}="{esc(e)}"' for i, e in enumerate(extra)]
(root / "fuzz/case_reader.dict").write_text("\n".join(out) + "\n")
print(f"fuzz/case_reader.dict: {len(tables)} tables, {len(leaves)} keys, {len(choices)} choices, {len(extra)} others")
