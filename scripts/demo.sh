#!/usr/bin/env bash
# The main job: build softgl, compile a lecture program unchanged against it, run it.
#   scripts/demo.sh [program.c]     (default: the lecture's four_spheres.c)
# Headless (the only mode so far), the program's first frame is written to
# target/demo/<program>.png, and the path is printed.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
src=${1:-c_examples/four_spheres.c}
name=$(basename "$src" .c)
mkdir -p target/demo
# The program is compiled exactly as written (Windows-style <gl/glut.h> and `void main`
# included); -w hides the compiler's remark about `void main`.
cc -w "$src" -o "target/demo/$name" -Iinclude -Ltarget/release -lsoftgl -lm "-Wl,-rpath,$PWD/target/release"
(cd target/demo && "./$name")
echo "target/demo/$name.png"
