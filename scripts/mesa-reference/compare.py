#!/usr/bin/env python3
"""Compares two folders of PNGs (e.g. llvmpipe references vs softpipe renders) with the same
rule tests/common/compare.rs applies:

  per-pixel difference d(p) = max( min_{q in 3x3(p)} maxchan|A(p) - B(q)|,
                                   min_{q in 3x3(p)} maxchan|B(p) - A(q)| )
  (each one-sided term forgives a one-pixel edge shift; taking the max of the two directions
   means a feature present in only one image is still caught)
  pass  <=>  fraction of pixels with d > 16 is at most 0.1 %  and  mean(d) <= 1.0

  python3 scripts/mesa-reference/compare.py [--diff OUTDIR] DIR_A DIR_B [name ...]

With --diff, writes OUTDIR/<name>-diff.png for every image that differs at all: red where the
forgiven difference is above 16, a green ramp for smaller ones, dimmed DIR_A elsewhere.

Needs numpy (Debian: python3-numpy). PNG decoding uses only zlib (8-bit RGB/RGBA/grey,
non-interlaced, as written by capture_shim.c and the png crate).
"""
import struct
import sys
import zlib
from pathlib import Path

try:
    import numpy as np
except ImportError:  # pyenv pythons lack Debian's numpy; fall back to the system one
    import os
    if sys.executable != "/usr/bin/python3" and os.path.exists("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    raise

THRESHOLD = 16
MAX_FRACTION = 0.001
MAX_MEAN = 1.0


def read_png(path):
    data = Path(path).read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    pos, idat, w = 8, b"", None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and interlace == 0, f"{path}: only 8-bit non-interlaced PNGs"
            chans = {0: 1, 2: 3, 4: 2, 6: 4}[ctype]
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    raw = zlib.decompress(idat)
    stride = w * chans
    out = np.zeros((h, stride), dtype=np.uint8)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, dtype=np.uint8, count=stride, offset=y * (stride + 1) + 1).astype(np.int32)
        if f == 0:
            cur = line
        elif f == 2:
            cur = (line + prev) & 255
        else:  # filters 1, 3, 4 depend on the left neighbour: do them byte by byte
            cur = np.zeros(stride, dtype=np.int32)
            for i in range(stride):
                a = cur[i - chans] if i >= chans else 0
                b = prev[i]
                c = prev[i - chans] if i >= chans else 0
                if f == 1:
                    p = a
                elif f == 3:
                    p = (a + b) // 2
                else:
                    pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                    p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                cur[i] = (line[i] + p) & 255
        out[y] = cur
        prev = cur
    img = out.reshape(h, w, chans)
    if chans == 1 or chans == 2:
        img = np.repeat(img[:, :, :1], 3, axis=2)
    return img[:, :, :3].astype(np.int16)


def one_sided(a, b):
    """min over the 3x3 neighbourhood q of p in b of maxchan|a(p) - b(q)|."""
    h, w, _ = a.shape
    pad = np.pad(b, ((1, 1), (1, 1), (0, 0)), mode="edge")
    best = np.full((h, w), 255, dtype=np.int16)
    for dy in (0, 1, 2):
        for dx in (0, 1, 2):
            d = np.abs(a - pad[dy:dy + h, dx:dx + w]).max(axis=2)
            best = np.minimum(best, d)
    return best


def write_png(path, img):
    h, w, _ = img.shape
    raw = b"".join(b"\x00" + img[y].astype(np.uint8).tobytes() for y in range(h))

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body
                + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))

    Path(path).write_bytes(b"\x89PNG\r\n\x1a\n"
                           + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def diff_image(a, d):
    lum = (a[:, :, 0] * 3 + a[:, :, 1] * 6 + a[:, :, 2]) // 40
    out = np.stack([lum, lum, lum], axis=2).astype(np.int32)
    small = (d > 0) & (d <= THRESHOLD)
    ramp = np.minimum(60 + 12 * d.astype(np.int32), 255)
    out[small] = np.stack([ramp // 2, ramp, np.zeros_like(ramp)], axis=2)[small]
    out[d > THRESHOLD] = [255, 0, 0]
    return out


def forgiven(a, b):
    return np.maximum(one_sided(a, b), one_sided(b, a))


def compare(a, b):
    if a.shape != b.shape:
        return None
    d = forgiven(a, b)
    over = float((d > THRESHOLD).mean())
    mean = float(d.mean())
    raw = np.abs(a - b).max(axis=2)
    return {
        "over": over,
        "mean": mean,
        "max": int(d.max()),
        "raw_differing": float((raw > 0).mean()),
        "raw_max": int(raw.max()),
        "pass": over <= MAX_FRACTION and mean <= MAX_MEAN,
    }


def main():
    args = sys.argv[1:]
    diff_dir = None
    if args[:1] == ["--diff"] and len(args) > 1:
        diff_dir = Path(args[1])
        diff_dir.mkdir(parents=True, exist_ok=True)
        args = args[2:]
    if len(args) < 2:
        print(__doc__)
        sys.exit(2)
    da, db = Path(args[0]), Path(args[1])
    names = args[2:] or sorted(p.stem for p in da.glob("*.png"))
    print(f"{'image':34} {'>16 (%)':>8} {'mean':>7} {'max':>4} | {'raw !=0 (%)':>11} {'raw max':>7}  verdict")
    bad = 0
    for n in names:
        pa, pb = da / f"{n}.png", db / f"{n}.png"
        if not pb.exists():
            print(f"{n:34} missing in {db}")
            bad += 1
            continue
        ia, ib = read_png(pa), read_png(pb)
        r = compare(ia, ib)
        if r is None:
            print(f"{n:34} size differs")
            bad += 1
            continue
        bad += not r["pass"]
        if diff_dir is not None and r["raw_differing"] > 0:
            write_png(diff_dir / f"{n}-diff.png", diff_image(ia, forgiven(ia, ib)))
        print(f"{n:34} {100 * r['over']:8.4f} {r['mean']:7.4f} {r['max']:4d} | "
              f"{100 * r['raw_differing']:11.4f} {r['raw_max']:7d}  {'pass' if r['pass'] else 'FAIL'}")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
