#!/usr/bin/env bash
# The benchmark harness: ../shared/bench/glbench.c built against softgl and against the
# system Mesa (llvmpipe and softpipe, under Xvfb), each workload run alternately on both
# several times; prints per workload the median ms per frame and the ratios, and writes
# the table to target/bench/table.md (BENCHMARKS.md quotes it).
#   scripts/bench.sh [-r ROUNDS] [-f FRAMES] [--no-softpipe] [workload...]
# Needs scripts/deps.sh --reference (Mesa's drivers, freeglut, Xvfb); installs them if missing.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds=5 frames=20 softpipe=1 workloads=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    -r) rounds=$2; shift 2 ;;
    -f) frames=$2; shift 2 ;;
    --no-softpipe) softpipe=0; shift ;;
    *) workloads+=("$1"); shift ;;
  esac
done
[[ ${#workloads[@]} -eq 0 ]] && workloads=(lecture spheres fill tiny texture)
bash scripts/deps.sh --reference
src=${GLBENCH_SRC:-../shared/bench/glbench.c}
[[ -f $src ]] || { echo "bench: $src not found (set GLBENCH_SRC)" >&2; exit 2; }
out=target/bench
mkdir -p "$out"
cargo build --release --quiet
lib=$PWD/target/release
# Without glTexImage2D in the headers, softgl's glbench is built without texturing (not run).
notex=""
grep -q "glTexImage2D" include/GL/gl.h || notex="-DGLBENCH_NO_TEXTURE"
cc -O2 $notex "$src" -o "$out/glbench-softgl" -Iinclude -L"$lib" -lsoftgl -lm "-Wl,-rpath,$lib"
cc -O2 "$src" -o "$out/glbench-mesa" -lglut -lGLU -lGL -lm

# One Xvfb for all Mesa runs.
display=:$((90 + RANDOM % 100))
Xvfb "$display" -screen 0 2048x1200x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true' EXIT
sleep 1

ms() { sed -n 's/.*ms_per_frame=\([0-9.]*\).*/\1/p'; }
# A Mesa run ends with a swap that Xvfb goes on processing after the program exits; on a
# 2-core machine that takes a core from the next run (softgl's 20-frame lecture measured
# up to 60% slower right after a Mesa run). So every run starts once Xvfb's CPU time has
# stopped growing (checked every 50 ms, for at most 2 s).
xvfb_cpu() { awk '{print $14 + $15}' "/proc/$xvfb/stat" 2>/dev/null || echo 0; }
settle() {
  local prev now i
  prev=$(xvfb_cpu)
  for ((i = 0; i < 40; i++)); do
    sleep 0.05
    now=$(xvfb_cpu)
    [[ $now == "$prev" ]] && return
    prev=$now
  done
}
run_softgl() { settle; SOFTGL_HEADLESS=1 SOFTGL_CAPTURE="$out/last.ppm" "$out/glbench-softgl" "$1" "$2" 2>/dev/null | ms; }
run_mesa() { settle; DISPLAY=$display LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=$1 "$out/glbench-mesa" "$2" "$3" 2>/dev/null | ms; }
median() { sort -g | awk '{a[NR]=$1} END {if (NR == 0) print ""; else if (NR % 2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }

table="$out/table.md"
{
  echo "| workload | softgl ms | llvmpipe ms | softgl/llvmpipe | softpipe ms | softgl/softpipe |"
  echo "|---|---:|---:|---:|---:|---:|"
} > "$table"
for w in "${workloads[@]}"; do
  s_list=() l_list=()
  if [[ -n $notex && $w == texture ]]; then
    echo "| texture | not run (no texturing yet) | | | | |" >> "$table"
    continue
  fi
  for ((i = 0; i < rounds; i++)); do
    s_list+=("$(run_softgl "$w" "$frames")")
    l_list+=("$(run_mesa llvmpipe "$w" "$frames")")
  done
  s=$(printf '%s\n' "${s_list[@]}" | median)
  l=$(printf '%s\n' "${l_list[@]}" | median)
  p="" pr=""
  if [[ $softpipe -eq 1 ]]; then
    # softpipe is 10-100x slower: one short run.
    p=$(run_mesa softpipe "$w" 2)
    pr=$(awk -v a="$s" -v b="$p" 'BEGIN { if (b > 0) printf "%.3f", a / b }')
  fi
  r=$(awk -v a="$s" -v b="$l" 'BEGIN { if (b > 0) printf "%.2f", a / b }')
  echo "$w: softgl ${s_list[*]} | llvmpipe ${l_list[*]}" >&2
  echo "| $w | $s | $l | $r | $p | $pr |" >> "$table"
done

# Peak memory of a 1920x1080 double-buffered depth window beyond the program's own:
# the fill workload's peak RSS minus that of the same program that exits in glutInit.
cat > "$out/baseline.c" <<'C'
#include <GL/glut.h>
#include <stdlib.h>
int main(int argc, char **argv) { glutInit(&argc, argv); return 0; }
C
cc -O2 "$out/baseline.c" -o "$out/baseline" -Iinclude -L"$lib" -lsoftgl -lm "-Wl,-rpath,$lib"
peak() { /usr/bin/time -f %M "$@" 2>&1 >/dev/null | tail -1; }
base=$(SOFTGL_HEADLESS=1 peak "$out/baseline")
fill=$(SOFTGL_HEADLESS=1 SOFTGL_CAPTURE=$out/fill.ppm peak "$out/glbench-softgl" fill 5)
echo "" >> "$table"
echo "Peak memory, 1920x1080 double-buffered RGBA + depth window (fill): $(( (fill - base) / 1024 )) MB beyond the program's own ($fill KiB peak RSS, $base KiB without a window)." >> "$table"
echo "" >> "$table"
echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/ {print $2}') GiB; SOFTGL_THREADS=${SOFTGL_THREADS:-default}; $rounds rounds of $frames frames, medians." >> "$table"
cat "$table"
