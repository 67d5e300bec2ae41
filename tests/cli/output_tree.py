"""The files of a run's output directory, compared byte for byte (the restart and MPI tests)."""
import filecmp, os

def tree(d, skip=(".seiche.lock",)):
    out = []
    for root, _, files in os.walk(d):
        for f in files:
            if f not in skip:
                out.append(os.path.relpath(os.path.join(root, f), d))
    return sorted(out)

def same_bytes(a, b, what, skip=(".seiche.lock",)):
    ta, tb = tree(a, skip), tree(b, skip)
    assert ta == tb, f"{what}: files differ:\n{sorted(set(ta) ^ set(tb))}"
    _, mismatch, errors = filecmp.cmpfiles(a, b, ta, shallow=False)
    assert not mismatch and not errors, f"{what}: these files differ byte for byte: {mismatch + errors}"
    return len(ta)
