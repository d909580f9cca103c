#!/usr/bin/env python3
"""Writes src/glut/teapot_data.rs: the Bezier control points and patches of Newell's teaset
(teapot, teacup, teaspoon) exactly as freeglut 3.4.0 has them in src/fg_teapot_data.h.

Source: freeglut 3.4.0, src/fg_teapot_data.h (sha256 below), as Debian packages it
(`apt-get source freeglut=3.4.0-1`, file freeglut_3.4.0.orig.tar.gz) or from the upstream
release tarball (https://github.com/freeglut/freeglut/releases/tag/v3.4.0).
License: freeglut's MIT/X11 license (the notice is copied into the generated file). The
data there is "derived from an archive uploaded by Juhana Kouhia" (teasetorig.gz, Newell's
teaset as Philip Schneider sent it in 1990), scaled and de-duplicated by freeglut.

Usage:
    scripts/gen_teapot.py PATH            # PATH: the .orig.tar.gz, an extracted freeglut
                                          # tree, or fg_teapot_data.h itself
    scripts/gen_teapot.py PATH --check    # exit 1 if the committed file differs

The output depends only on the input file (checked by its hash), so running it again
reproduces the committed file byte for byte.
"""

import hashlib
import io
import os
import re
import sys
import tarfile

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "src", "glut", "teapot_data.rs")
SHA256 = "e0ae6c85628d5e2cf04c937c1dccd1d518188e76b194da007f3d14e993d7349e"

LICENSE = """\
Copyright (c) 1999-2000 Pawel W. Olszta. All Rights Reserved. (freeglut's COPYING: "Freeglut
code without an explicit copyright is covered by the following copyright")

Permission is hereby granted, free of charge, to any person obtaining a
copy of this software and associated documentation files (the "Software"),
to deal in the Software without restriction, including without limitation
the rights to use, copy, modify, merge, publish, distribute, sublicense,
and/or sell copies of the Software, and to permit persons to whom the
Software is furnished to do so, subject to the following conditions:

The above copyright notice and this permission notice shall be included
in all copies or substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS
OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT.  IN NO EVENT SHALL
PAWEL W. OLSZTA BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER
IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN
CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE."""


def read_source(path):
    """The bytes of fg_teapot_data.h from a tarball, a source tree or the file."""
    if os.path.isdir(path):
        for cand in ("src/fg_teapot_data.h", "fg_teapot_data.h"):
            p = os.path.join(path, cand)
            if os.path.exists(p):
                with open(p, "rb") as f:
                    return f.read()
        sys.exit(f"{path}: no src/fg_teapot_data.h inside")
    if path.endswith((".tar.gz", ".tgz", ".tar.xz", ".tar")):
        with tarfile.open(path) as t:
            for m in t.getmembers():
                if m.name.endswith("/src/fg_teapot_data.h"):
                    return t.extractfile(m).read()
        sys.exit(f"{path}: no src/fg_teapot_data.h inside")
    with open(path, "rb") as f:
        return f.read()


def array_body(text, name):
    """The text between the braces of `static ... name[...]... = { ... };`."""
    m = re.search(r"static\s+\w+\s+" + re.escape(name) + r"\s*\[[^=]*=\s*\{(.*?)\};", text, re.S)
    if not m:
        sys.exit(f"array {name} not found")
    return re.sub(r"/\*.*?\*/", "", m.group(1), flags=re.S)


def rows(body):
    return [r for r in re.findall(r"\{([^{}]*)\}", body)]


def patches(text, name):
    out = []
    for r in rows(array_body(text, name)):
        vals = [int(v) for v in r.replace(",", " ").split()]
        assert len(vals) == 16, (name, vals)
        out.append(vals)
    return out


def points(text, name):
    out = []
    for r in rows(array_body(text, name)):
        vals = [v.strip() for v in r.split(",") if v.strip()]
        assert len(vals) == 3, (name, vals)
        for v in vals:
            assert re.fullmatch(r"-?\d+\.\d+f", v), v
        out.append([v[:-1] for v in vals])
    return out


def emit(name_p, name_c, what, pts, pats):
    w = max(len(v) for p in pts for v in p)
    lines = []
    lines.append(f"/// The {what}'s patches: 16 control point indices each, row by row.")
    lines.append("#[rustfmt::skip]")
    lines.append(f"pub const {name_p}: [[u8; 16]; {len(pats)}] = [")
    for p in pats:
        assert all(0 <= i < len(pts) for i in p)
        lines.append("    [" + ", ".join(f"{i:3}" for i in p) + "],")
    lines.append("];")
    lines.append("")
    lines.append(f"/// The {what}'s control points (x, y, z), as freeglut's `GLfloat` literals.")
    lines.append("#[rustfmt::skip]")
    lines.append(f"pub const {name_c}: [[f32; 3]; {len(pts)}] = [")
    for p in pts:
        lines.append("    [" + ", ".join(f"{v:>{w}}" for v in p) + "],")
    lines.append("];")
    return lines


def main():
    args = [a for a in sys.argv[1:] if a != "--check"]
    check = "--check" in sys.argv[1:]
    if len(args) != 1:
        sys.exit(__doc__)
    src = read_source(args[0])
    digest = hashlib.sha256(src).hexdigest()
    if SHA256 != "%%" "SHA%%" and digest != SHA256:
        sys.exit(f"fg_teapot_data.h has sha256 {digest}, expected {SHA256} (freeglut 3.4.0)")
    text = src.decode("latin-1")
    out = []
    out.append("// @generated by scripts/gen_teapot.py: do not edit.")
    out.append("//")
    out.append("// Newell's teaset (teapot, teacup, teaspoon) as freeglut 3.4.0 has it in")
    out.append(f"// src/fg_teapot_data.h (sha256 {digest}).")
    out.append("// freeglut: \"data derived from an archive uploaded by Juhana Kouhia, downloaded from")
    out.append("// ftp://ftp.funet.fi/pub/sci/graphics/packages/objects/teasetorig.gz\", scaled to")
    out.append("// freeglut's teapot size, with duplicate control points removed and a bottom added")
    out.append("// to the teapot. freeglut's license for that file:")
    out.append("//")
    for l in LICENSE.splitlines():
        out.append(("// " + l).rstrip())
    out.append("")
    out.append("#![allow(clippy::excessive_precision)] // the literals as freeglut writes them")
    out.append("")
    for pname, cname, what in (
        ("TEAPOT_PATCHES", "TEAPOT_POINTS", "teapot"),
        ("TEACUP_PATCHES", "TEACUP_POINTS", "teacup"),
        ("TEASPOON_PATCHES", "TEASPOON_POINTS", "teaspoon"),
    ):
        pats = patches(text, "patchdata_" + what)
        pts = points(text, "cpdata_" + what)
        out.extend(emit(pname, cname, what, pts, pats))
        out.append("")
    data = "\n".join(out).rstrip("\n") + "\n"
    if check:
        with open(OUT, encoding="utf-8") as f:
            if f.read() != data:
                sys.exit(f"{OUT} differs from what the script writes")
        return
    with open(OUT, "w", encoding="utf-8", newline="\n") as f:
        f.write(data)
    print(f"wrote {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
