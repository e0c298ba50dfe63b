"""Short names.

All files of one call are renamed together:
* global symbols (functions -- all overloads of a name share one symbol --,
  struct types, globals, renamable interface variables) are grouped by
  their original name across the files, so a vertex `out` and a fragment
  `in` of the same name get the same new name; a group is renamed only if
  every member may be renamed;
* groups are ordered by total use count, most used first, and get the
  shortest free names;
* locals and parameters are named per function, again most used first,
  from the same sequence of names, so different functions reuse the same
  short names.  A local never takes the name of a global function or
  struct type, nor of a global variable the function uses;
* struct members get one global mapping by name (fields are accessed by
  name without type information); members of interface blocks, members of
  structs used by interface variables and swizzle-like names are kept.
No new name is a keyword, a built-in, a kept name or any identifier used but
not declared in the files.
"""
import string

from .glsl_names import is_reserved

_FIRST = string.ascii_lowercase + string.ascii_uppercase
_REST = _FIRST + string.digits + '_'


def name_sequence():
    for c in _FIRST:
        yield c
    for a in _FIRST:
        for b in _REST:
            yield a + b
    for a in _FIRST:
        for b in _REST:
            for c in _REST:
                yield a + b + c


def _names():
    for n in name_sequence():
        if not is_reserved(n):
            yield n


def rename(analyses, keep=()):
    """Rename the translation units behind `analyses` in place. Returns the
    mapping {old global name: new name}."""
    keep = set(keep)
    reserved = set(keep)
    groups = {}
    for a in analyses:
        reserved |= a.externals
        for s in a.symbols:
            if s.func is None:
                groups.setdefault(s.name, []).append(s)
            elif not s.renamable:
                reserved.add(s.name)
    renamable = {}
    for name, syms in groups.items():
        if all(s.renamable for s in syms):
            renamable[name] = syms
        else:
            reserved.add(name)
    mapping = {}
    used = set(reserved)
    order = sorted(renamable, key=lambda n: (-sum(len(s.refs) for s in renamable[n]), n))
    gen = _names()
    for name in order:
        for new in gen:
            if new not in used:
                break
        mapping[name] = new
        used.add(new)
        for s in renamable[name]:
            for r in s.refs:
                r.name = new
            s.name = new
    # locals
    for a in analyses:
        unit_globals = set()
        for s in a.symbols:
            if s.func is None and s.kind in ('func', 'struct'):
                unit_globals.add(s.name)
        for f, locs in a.func_locals.items():
            avoid = set(reserved) | unit_globals | {g.name for g in a.func_globals[f]}
            # one walk along the name sequence per function: every name before the walk's
            # position is avoided or already given, so the next free one is ahead (linear in
            # the number of locals, not quadratic)
            free = (n for n in _names() if n not in avoid)
            for s in sorted(locs, key=lambda s: -len(s.refs)):
                if not s.renamable:
                    continue
                new = next(free)
                for r in s.refs:
                    r.name = new
                s.name = new
    # struct members
    kept = set(keep)
    members = {}
    for a in analyses:
        kept |= a.kept_members
        for d in a.member_decls:
            members[d.name] = members.get(d.name, 0) + 1
        for fnode in a.fields:
            members[fnode.name] = members.get(fnode.name, 0) + 1
    declared = set()
    for a in analyses:
        declared |= {d.name for d in a.member_decls}
    mnames = sorted((n for n in declared if n not in kept),
                    key=lambda n: (-members.get(n, 0), n))
    mmap = {}
    mused = set(kept)
    gen = _names()
    for n in mnames:
        for new in gen:
            if new not in mused:
                break
        mmap[n] = new
        mused.add(new)
    for a in analyses:
        for d in a.member_decls:
            if d.name in mmap:
                d.name = mmap[d.name]
        for fnode in a.fields:
            if fnode.name in mmap:
                fnode.name = mmap[fnode.name]
    return mapping
