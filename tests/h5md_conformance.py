"""Checks a file against the rules of H5MD 1.1 (https://www.nongnu.org/h5md/h5md.html) and of its units module
1.0 (https://www.nongnu.org/h5md/modules/units.html), as their text states them; each rule below quotes or
paraphrases the section it comes from. violations(path) lists what breaks a rule, [] for a conforming file.
    /usr/bin/python3 tests/h5md_conformance.py FILE.h5
"""
import re
import sys

import h5py
import numpy as np

# Units module, "The SI unit system": the allowed symbols, the constants, and the SI prefixes a symbol may carry.
SYMBOLS = {"m", "Ang", "L", "s", "Hz", "kg", "g", "u", "N", "dyn", "Pa", "bar", "atm", "poise", "J", "cal", "erg",
           "eV", "W", "K", "mol", "A", "C", "V", "cd", "rad", "degree", "pi", "kB", "Nav", "c", "e"}
PREFIXES = ["da", "E", "P", "T", "G", "M", "k", "h", "d", "c", "m", "u", "n", "p", "f", "a"]
NUMBER = re.compile(r"^[0-9]+(\.[0-9]+)?([eE][+-]?[0-9]+)?$|^10[+-][0-9]+$")
FACTOR = re.compile(r"^([A-Za-z]+)([+-][1-9][0-9]*)?$")


def symbol_ok(symbol):
    return symbol in SYMBOLS or any(symbol.startswith(p) and symbol[len(p):] in SYMBOLS for p in PREFIXES)


def unit_string_problems(text):
    """Units module, "Unit string": "a sequence of unit factors separated by a space. A unit factor is either a number
    (an integer or a decimal fraction) or a unit symbol optionally followed by a non-zero, signed integer indicating
    the power to which this factor is raised. Each unit symbol may occur only once. There may also be at most one
    numeric factor, which must be the first one." """
    if text == "" or text != text.strip() or "  " in text:
        return [f"unit {text!r}: not factors separated by single spaces"]
    problems, seen = [], set()
    for k, factor in enumerate(text.split(" ")):
        if NUMBER.match(factor):
            if k != 0:
                problems.append(f"unit {text!r}: numeric factor {factor!r} is not the first")
            continue
        m = FACTOR.match(factor)
        if not m or not symbol_ok(m.group(1)):
            problems.append(f"unit {text!r}: {factor!r} is neither a number nor an SI symbol with a signed power")
            continue
        if m.group(1) in seen:
            problems.append(f"unit {text!r}: symbol {m.group(1)!r} occurs twice")
        seen.add(m.group(1))
    return problems


def is_fixed_string(attr_id):
    t = attr_id.get_type()
    return t.get_class() == h5py.h5t.STRING and not t.is_variable_str()


def scalar_string_attr(obj, name, where, ascii=False):
    """A scalar attribute of fixed-length string datatype (H5MD 1.1 states every string attribute so)."""
    if name not in obj.attrs:
        return [f"{where}: attribute {name} is missing"]
    a = h5py.h5a.open(obj.id, name.encode())
    problems = []
    if not is_fixed_string(a):
        problems.append(f"{where}: attribute {name} is not a fixed-length string")
    elif ascii and a.get_type().get_cset() != h5py.h5t.CSET_ASCII:
        problems.append(f"{where}: attribute {name} is not in the ASCII character set")
    if a.get_space().get_simple_extent_type() != h5py.h5s.SCALAR:
        problems.append(f"{where}: attribute {name} is not scalar")
    return problems


def version_attr(obj, where):
    """`version`: "of Integer datatype and of simple dataspace of rank 1 and size 2"."""
    v = obj.attrs.get("version")
    if v is None or not isinstance(v, np.ndarray) or v.dtype.kind not in "iu" or v.shape != (2,):
        return [f"{where}: version is not Integer[2]"]
    return []


def is_integer(d):
    return d.dtype.kind in "iu"


def element(obj, where, problems):
    """An H5MD element: a time-independent dataset, or a time-dependent group with step, (time) and value, where
    "the first dimension of value must match the unique dimension of step and time", step is Integer with values "in
    monotonically increasing order", and time is Float or Integer, also increasing. Returns the value dataset and
    whether it is time-dependent."""
    if isinstance(obj, h5py.Dataset):
        return obj, False
    for name in ("step", "value"):
        if name not in obj or not isinstance(obj[name], h5py.Dataset):
            problems.append(f"{where}: a time-dependent element without dataset {name}")
            return None, True
    step, value = obj["step"], obj["value"]
    if not is_integer(step):
        problems.append(f"{where}/step: not of Integer type")
    if step.ndim == 1:
        n = step.shape[0]
        if np.any(np.diff(step[()]) <= 0):
            problems.append(f"{where}/step: not monotonically increasing")
        if value.ndim < 1 or value.shape[0] != n:
            problems.append(f"{where}/value: first dimension {value.shape[:1]} does not match step's {n}")
        if "time" in obj:
            time = obj["time"]
            if time.dtype.kind not in "fiu" or time.shape != (n,):
                problems.append(f"{where}/time: not Float or Integer of the dimension of step")
            elif np.any(np.diff(time[()]) <= 0):
                problems.append(f"{where}/time: not monotonically increasing")
    elif step.ndim != 0:
        problems.append(f"{where}/step: neither explicit [variable] nor fixed [] storage")
    return value, True


def units_in_element(obj, where, problems):
    """Units module, "Unit attribute": `unit` on the datasets value and time of a time-dependent element, or on the
    dataset itself; "of scalar dataspace and fixed-length String datatype using the ASCII character set"."""
    datasets = [(where, obj)] if isinstance(obj, h5py.Dataset) else [
        (f"{where}/{n}", obj[n]) for n in ("value", "time") if n in obj]
    for w, d in datasets:
        if "unit" in d.attrs:
            problems += scalar_string_attr(d, "unit", w, ascii=True)
            problems += unit_string_problems(d.attrs["unit"].decode())
    if isinstance(obj, h5py.Group) and "step" in obj and "unit" in obj["step"].attrs:
        problems.append(f"{where}/step: a step is a count of integration steps and carries no unit")


def violations(path):
    problems = []
    with h5py.File(path, "r") as f:
        # "H5MD root level ... h5md: It is the only mandatory group at the root level of H5MD."
        if "h5md" not in f:
            return ["/h5md is missing"]
        h5md = f["h5md"]
        problems += version_attr(h5md, "/h5md")
        if "version" in h5md.attrs and list(h5md.attrs["version"][:1]) != [1]:
            problems.append("/h5md: not major version 1")
        # "author: A group that contains metadata on the person responsible for the simulation": name (the author's
        # real name), optional email "of the form email@domain.tld".
        if "author" not in h5md:
            problems.append("/h5md/author is missing")
        else:
            author = h5md["author"]
            problems += scalar_string_attr(author, "name", "/h5md/author")
            if "email" in author.attrs:
                problems += scalar_string_attr(author, "email", "/h5md/author")
                if not re.match(r"^[^@\s]+@[^@\s]+\.[^@\s]+$", author.attrs["email"].decode()):
                    problems.append("/h5md/author: email is not of the form email@domain.tld")
        # "creator: A group that contains metadata on the program that created the H5MD structure": name, version.
        if "creator" not in h5md:
            problems.append("/h5md/creator is missing")
        else:
            for name in ("name", "version"):
                problems += scalar_string_attr(h5md["creator"], name, "/h5md/creator")
            if "author" in h5md and "name" in h5md["author"].attrs and "name" in h5md["creator"].attrs and \
                    h5md["author"].attrs["name"] == h5md["creator"].attrs["name"]:
                problems.append("/h5md/author: names the program (the creator), not a person")
        # "Modules ... stored as subgroups within the group h5md/modules. Each module holds its version number."
        modules = h5md.get("modules", {})
        for name, module in modules.items():
            problems += version_attr(module, f"/h5md/modules/{name}")
        # Units module, "Unit system definition": a `system` attribute, "of scalar dataspace and fixed-length string".
        if "units" in modules:
            problems += scalar_string_attr(modules["units"], "system", "/h5md/modules/units")

        if "particles" in f:
            for name, group in f["particles"].items():
                where = f"/particles/{name}"
                # "Simulation box ... must be contained within each of the subgroups of the particles group."
                if "box" not in group:
                    problems.append(f"{where}/box is missing")
                    continue
                box = group["box"]
                dim = box.attrs.get("dimension")
                if dim is None or np.ndim(dim) != 0 or not np.issubdtype(np.asarray(dim).dtype, np.integer):
                    problems.append(f"{where}/box: dimension is not a scalar Integer")
                    continue
                D = int(dim)
                boundary = [b.decode() for b in box.attrs.get("boundary", [])]
                if len(boundary) != D or any(b not in ("periodic", "none") for b in boundary):
                    problems.append(f"{where}/box: boundary is not D strings 'periodic' or 'none'")
                if "edges" in box and isinstance(box["edges"], h5py.Dataset) and box["edges"].shape not in ((D,), (D, D)):
                    problems.append(f"{where}/box/edges: neither a D-vector nor a D x D matrix")
                if "edges" not in box and "periodic" in boundary:
                    problems.append(f"{where}/box: edges may be omitted only when every boundary is none")
                counts = set()
                for ename, obj in group.items():
                    if ename == "box":
                        continue
                    ewhere = f"{where}/{ename}"
                    value, timed = element(obj, ewhere, problems)
                    if value is None:
                        continue
                    units_in_element(obj, ewhere, problems)
                    # "For each dataset, the particle index is accommodated by the second (first, in the case of
                    # time-independence) array dimension."
                    axis = 1 if timed else 0
                    if value.ndim > axis:
                        counts.add(value.shape[axis])
                    # position, velocity, force: vectors of D components; mass Float; species Enumeration or
                    # Integer; id Integer, "unique within the given particle subgroup".
                    if ename in ("position", "velocity", "force", "image") and value.shape[-1:] != (D,):
                        problems.append(f"{ewhere}: not vectors of dimension {D}")
                    if ename == "mass" and value.dtype.kind != "f":
                        problems.append(f"{ewhere}: not of Float type")
                    if ename == "species" and h5py.check_enum_dtype(value.dtype) is None and not is_integer(value):
                        problems.append(f"{ewhere}: neither Enumeration nor Integer")
                    if ename == "id":
                        if not is_integer(value):
                            problems.append(f"{ewhere}: not of Integer type")
                        ids = value[()]
                        rows = ids if timed else ids[None, :]
                        if any(len(set(r.tolist())) != len(r) for r in rows):
                            problems.append(f"{ewhere}: identifiers are not unique")
                if len(counts) > 1:
                    problems.append(f"{where}: elements disagree on the number of particles {sorted(counts)}")
        # "Observables group ... Each observable is stored as an H5MD element."
        if "observables" in f:
            def walk(group, where):
                for name, obj in group.items():
                    w = f"{where}/{name}"
                    if isinstance(obj, h5py.Group) and "value" not in obj and "step" not in obj:
                        walk(obj, w)  # a subgroup of observables of a subset of the particles
                        continue
                    value, _ = element(obj, w, problems)
                    if value is not None:
                        units_in_element(obj, w, problems)
            walk(f["observables"], "/observables")
        # Units module: it "defines how physical units are attached"; a file that attaches them declares it.
        uses_units = f.visititems(lambda name, o: True if isinstance(o, h5py.Dataset) and "unit" in o.attrs else None)
        if uses_units and "units" not in modules:
            problems.append("unit attributes are used but /h5md/modules/units is not declared")
    return problems


if __name__ == "__main__":
    found = violations(sys.argv[1])
    for p in found:
        print(p)
    sys.exit(1 if found else 0)
