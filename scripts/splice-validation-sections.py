#!/usr/bin/python3
"""Splices the cases of a partial full-resolution `seiche validate NAME... -o DIR` run into
docs/validation.md, after a fix that changes only those cases:

    seiche validate cavity --threads 2 -o /tmp/cav
    scripts/splice-validation-sections.py /tmp/cav

For each case section of DIR/report.md ("## <title>" to the next "## "), the section of the same
title in docs/validation.md is replaced (a case the file does not have yet is appended, its rows
at the ends of the summary's tables), the case's rows of the summary table are replaced by the
new report's, its row of the wall-time table gets the new time marked "(rerun)", and the figures
the new section shows are copied to docs/validation/. The lines of the header that say which
sections come from reruns are left to the person who runs this (the script prints the run's
header line to quote). Refuses a quick run's report.

A run made with `--formulation NAME...` (Riemann SPH, ISPH, or the Lobovsky section's WCSPH with
DualSPHysics' walls, `dbc`; not WCSPH, whose checks carry no prefix) holds only those formulations' parts of each case; each case keeps its section, and only
those parts are replaced: the subsections titled "### <formulation>..." (inserted before the
checks when the section had none), the check rows named "<formulation>: ..." or
"<formulation>, ..." in the section and in the summary, and the figures the new part shows
(replaced where the section has the same file, added before its wall time otherwise). The
case's wall-time row is left as it was.
"""
import pathlib
import re
import shutil
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "validation.md"


def sections(text):
    """Title -> (start, end) character offsets of each '## ' section."""
    heads = [m for m in re.finditer(r"^## (.+)$", text, flags=re.M)]
    out = {}
    for i, m in enumerate(heads):
        end = heads[i + 1].start() if i + 1 < len(heads) else len(text)
        out[m.group(1).strip()] = (m.start(), end)
    return out


def table_rows(text, header_prefix):
    """The rows (lines) of the first Markdown table whose header starts with header_prefix."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if line.startswith(header_prefix):
            rows = []
            for row in lines[i + 2:]:
                if not row.startswith("|"):
                    break
                rows.append(row)
            return rows
    return []


NAMES = {"riemann": "Riemann SPH", "isph": "ISPH", "dbc": "WCSPH, DualSPHysics' walls"}


def is_part_row(row, names):
    """A table row of a check named after one of the formulations."""
    return any(row.startswith(f"| {n}: ") or row.startswith(f"| {n}, ") for n in names)


def splice_part(old, new, names):
    """The section `old` with the formulations' parts replaced by those of the section `new`."""
    def blocks(text):
        """Subsections '### <name>...' as (start, end): to the next '### ', '**Checks.**', figure or wall time."""
        out = []
        for m in re.finditer(r"^### (.+)$", text, flags=re.M):
            title = m.group(1).strip()
            if not any(title == n or title.startswith(n + ",") for n in names):
                continue
            stop = re.compile(r"^(### |\*\*Checks\.\*\*|!\[|Wall time of the case)", flags=re.M)
            e = stop.search(text, m.end())
            out.append((m.start(), e.start() if e else len(text)))
        return out

    parts = "".join(new[a:b] for a, b in blocks(new))
    old_blocks = blocks(old)
    if old_blocks:
        a, b = old_blocks[0][0], old_blocks[-1][1]
        if any(old_blocks[k][1] != old_blocks[k + 1][0] for k in range(len(old_blocks) - 1)):
            sys.exit("splice-validation-sections: the formulation's subsections are not together in docs/validation.md")
        old = old[:a] + parts + old[b:]
    else:
        k = old.index("**Checks.**")
        old = old[:k] + parts + old[k:]
    # The check rows: the old ones go, the new ones take the first one's place (or end the table).
    lines = old.splitlines()
    new_rows = [r for r in new.splitlines() if r.startswith("| ") and is_part_row(r, names)]
    head = next(i for i, line in enumerate(lines) if line.startswith("| check | criterion |"))
    end = head + 2
    while end < len(lines) and lines[end].startswith("|"):
        end += 1
    table = lines[head + 2:end]
    idx = [i for i, r in enumerate(table) if is_part_row(r, names)]
    at = idx[0] if idx else len(table)
    table = [r for i, r in enumerate(table) if i not in idx]
    table[at:at] = new_rows
    lines[head + 2:end] = table
    old = "\n".join(lines) + "\n"
    # The figures.
    for m in re.finditer(r"^!\[[^\]]*\]\(plots/([^)]+)\)\n\n\*.*\*\n\n", new, flags=re.M):
        block = m.group(0).replace("](plots/", "](validation/")
        f = re.escape(m.group(1))
        o = re.search(r"^!\[[^\]]*\]\(validation/" + f + r"\)\n\n\*.*\*\n\n", old, flags=re.M)
        if o:
            old = old[:o.start()] + block + old[o.end():]
        else:
            k = old.index("Wall time of the case")
            old = old[:k] + block + old[k:]
    return old


def add_sections(doc, new, new_secs, titles):
    """doc with the sections `titles` of the report `new` appended, their check rows at the end of the
    summary's check table and their wall-time rows before its total."""
    for title in titles:
        a, b = new_secs[title]
        body = new[a:b].replace("](plots/", "](validation/")
        doc = doc.rstrip("\n") + "\n\n" + body.rstrip("\n") + "\n"
    lines = doc.splitlines()
    checks = table_rows(new, "| case | check |")
    head = next(i for i, line in enumerate(lines) if line.startswith("| case | check |"))
    end = head + 2
    while end < len(lines) and lines[end].startswith("|"):
        end += 1
    lines[end:end] = [r for r in checks for t in titles if r.startswith(f"| {t} |")]
    times = [r for r in table_rows(new, "| case | wall time |") for t in titles if r.startswith(f"| [{t}](")]
    total = next(i for i, line in enumerate(lines) if line.startswith("| all ("))
    lines[total:total] = times
    return "\n".join(lines) + "\n"


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    src = pathlib.Path(sys.argv[1])
    new = (src / "report.md").read_text()
    if "Full run." not in new:
        sys.exit(f"splice-validation-sections: {src}/report.md is not the report of a full run")
    doc = DOC.read_text()
    new_secs = sections(new)
    cases = [t for t in new_secs if t != "Summary"]
    doc_secs = sections(doc)
    missing = [t for t in cases if t not in doc_secs]
    header = next((line for line in new.splitlines() if line.startswith("Made by")), "")
    m = re.search(r"--formulation((?: +(?:wcsph|riemann|isph|dbc))+)", header)
    if missing and m:
        sys.exit(f"splice-validation-sections: docs/validation.md has no section {missing} (a new case: run it whole)")
    if missing:  # new cases: their sections go at the end, their rows at the ends of the two summary tables
        doc = add_sections(doc, new, new_secs, missing)
        doc_secs = sections(doc)
        print(f"splice-validation-sections: new section(s) {missing}; the header's list of runs and the total wall "
              f"time are left to you")
    if m:
        keys = m.group(1).split()
        if "wcsph" in keys:
            sys.exit("splice-validation-sections: a --formulation run with WCSPH: splice whole sections (run without it)")
        names = [NAMES[k] for k in keys]
        for title in sorted(cases, key=lambda t: doc_secs[t][0], reverse=True):
            a, b = new_secs[title]
            s, e = doc_secs[title]
            doc = doc[:s] + splice_part(doc[s:e], new[a:b], names) + doc[e:]
        lines = doc.splitlines()
        new_rows = table_rows(new, "| case | check |")
        for title in cases:
            prefix = f"| {title} | "
            idx = [i for i, line in enumerate(lines) if line.startswith(prefix) and is_part_row("| " + line[len(prefix):], names)]
            repl = [r for r in new_rows if r.startswith(prefix)]
            if idx:
                at = idx[0]
            else:  # after the case's last row
                at = max(i for i, line in enumerate(lines) if line.startswith(prefix)) + 1
            lines = [line for i, line in enumerate(lines) if i not in idx]
            lines[at:at] = repl
        figs = set()
        for title in cases:
            a, b = new_secs[title]
            figs.update(re.findall(r"\]\(plots/([^)]+\.png)\)", new[a:b]))
        for f in sorted(figs):
            shutil.copy(src / "plots" / f, ROOT / "docs" / "validation" / f)
        DOC.write_text("\n".join(lines) + "\n")
        print(f"splice-validation-sections: {', '.join(names)} in {len(cases)} section(s) ({'; '.join(cases)}), "
              f"{len(figs)} figure(s)")
        print(f"the run: {header}")
        return

    # 1. The sections themselves, last first so that the offsets stay valid.
    for title in sorted(cases, key=lambda t: doc_secs[t][0], reverse=True):
        a, b = new_secs[title]
        body = new[a:b].replace("](plots/", "](validation/")
        if not body.endswith("\n\n"):
            body = body.rstrip("\n") + "\n\n"
        s, e = doc_secs[title]
        doc = doc[:s] + body + doc[e:]

    # 2. The summary rows of each case: the old rows go, the new ones take the first one's place.
    new_rows = table_rows(new, "| case | check |")
    lines = doc.splitlines()
    for title in cases:
        prefix = f"| {title} |"
        idx = [i for i, line in enumerate(lines) if line.startswith(prefix)]
        if not idx:
            sys.exit(f"splice-validation-sections: no summary row for '{title}'")
        repl = [r for r in new_rows if r.startswith(prefix)]
        lines = lines[:idx[0]] + repl + [line for i, line in enumerate(lines[idx[0]:], idx[0]) if i not in idx]

    # 3. The wall-time row: "| [title](#anchor) | time |".
    times = {}
    for row in table_rows(new, "| case | wall time |"):
        m = re.match(r"^\| \[(.+?)\]\(#.*?\) \| (.+?) \|$", row)
        if m:
            times[m.group(1)] = m.group(2)
    for i, line in enumerate(lines):
        m = re.match(r"^(\| \[(.+?)\]\(#.*?\) \| )(.+?)( \|)$", line)
        if m and m.group(2) in cases and m.group(2) in times:
            lines[i] = f"{m.group(1)}{times[m.group(2)]} (rerun){m.group(4)}"
    doc = "\n".join(lines) + "\n"

    # 4. The figures.
    figs = set()
    for title in cases:
        a, b = new_secs[title]
        figs.update(re.findall(r"\]\(plots/([^)]+\.png)\)", new[a:b]))
    (ROOT / "docs" / "validation").mkdir(exist_ok=True)
    for f in sorted(figs):
        shutil.copy(src / "plots" / f, ROOT / "docs" / "validation" / f)

    DOC.write_text(doc)
    header = next((line for line in new.splitlines() if line.startswith("Made by")), "")
    print(f"splice-validation-sections: {len(cases)} section(s) ({'; '.join(cases)}), {len(figs)} figure(s)")
    print(f"the run: {header}")


if __name__ == "__main__":
    main()
