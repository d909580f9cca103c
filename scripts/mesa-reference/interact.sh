#!/usr/bin/env bash
# Plays a SOFTGL_EVENTS script against the SYSTEM Mesa + freeglut build of an example, under a
# private Xvfb, with real X input (xdotool), and writes the frames its `capture` steps ask for:
# the reference images for softgl's scripted-input tests.
#
#   scripts/mesa-reference/interact.sh [options] EXAMPLE EVENTS_FILE
#
#   EXAMPLE         a name (interactive), a file name (interactive.c) or a path
#   EVENTS_FILE     steps, one per line (lines starting with # and blank lines are skipped; a
#                   line may also hold several steps separated by `;`), e.g.
#                   c_examples/interactive.events
#   --out DIR       where `capture NAME` writes NAME (its file name part); default tests/ref
#                   for llvmpipe, target/mesa-reference/<driver> otherwise
#   --driver NAME   Gallium driver: llvmpipe (default) or softpipe
#   --trace FILE    where the callback trace goes (default target/mesa-reference/<name>.trace):
#                   every step as "# step", then each callback freeglut made because of it
#   --settle MS     a step is done when no frame and no callback came for MS ms (default 300)
#   --keep          keep the build folder (target/mesa-reference/interact-build)
#
# Steps (window pixels, origin top left, as GLUT reports them):
#   key [MODS+]C          C: a character (a, 1, +, -, ...) or space esc enter tab backspace
#                         delete; MODS: shift, ctrl, alt joined by + (key shift+b)
#   special [MODS+]NAME   F1..F12 LEFT UP RIGHT DOWN PAGE_UP PAGE_DOWN HOME END INSERT
#   press|release|click [MODS+]BUTTON X Y    BUTTON: left middle right
#   wheel up|down X Y     one wheel notch: X buttons 4/5 (GLUT buttons 3/4, down then up)
#   move X Y              pointer motion (active while a button is held, passive otherwise)
#   menu BUTTON ENTRY     choose item ENTRY (from 1; 2.1 = item 1 of the submenu at item 2) of
#                         the pop-up menu on BUTTON, opened where the pointer is (see play_menu
#                         for the clicks); afterwards the pointer is back where it was
#   reshape W H           resize the window
#   idle N | wait MS      let the program run (a sleep; the reference has a real clock)
#   capture NAME          write the latest frame of the window to DIR/NAME
#   quit                  end the program
#
# How: like render.sh, the example is compiled against the system headers (-I shim) and run
# with LD_PRELOAD=capture_shim.so, here in its stream mode (SOFTGL_REF_STREAM: the shim writes
# every frame the window shows, atomically, plus a frame count and the X window id) and trace
# mode (SOFTGL_REF_TRACE: every callback freeglut makes is logged). After each step the script
# waits until the frame count and the trace have been still for --settle ms, so each step is
# handled (and drawn) on its own before the next one is sent.
#
# The pointer starts outside the window (Xvfb puts it in the screen centre, the window is at
# 100,100); keys go to the window under the pointer (no window manager: focus follows the
# pointer), so a `move` into the window must come before the first key.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"

driver=llvmpipe
out=""
trace_out=""
settle_ms=300
keep=0
positional=()
while [ $# -gt 0 ]; do
    case "$1" in
        --driver) driver="$2"; shift 2 ;;
        --driver=*) driver="${1#*=}"; shift ;;
        --out) out="$2"; shift 2 ;;
        --out=*) out="${1#*=}"; shift ;;
        --trace) trace_out="$2"; shift 2 ;;
        --trace=*) trace_out="${1#*=}"; shift ;;
        --settle) settle_ms="$2"; shift 2 ;;
        --settle=*) settle_ms="${1#*=}"; shift ;;
        --keep) keep=1; shift ;;
        -h|--help) sed -n '2,44p' "$0"; exit 0 ;;
        -*) echo "interact.sh: unknown option $1" >&2; exit 2 ;;
        *) positional+=("$1"); shift ;;
    esac
done
[ ${#positional[@]} -eq 2 ] || { echo "usage: interact.sh [options] EXAMPLE EVENTS_FILE (--help)" >&2; exit 2; }
example="${positional[0]}"
events="${positional[1]}"

if [ -f "$example" ]; then src="$example"; else src="$repo/c_examples/${example%.c}.c"; fi
[ -f "$src" ] || { echo "interact.sh: no such example: $example" >&2; exit 2; }
src="$(cd "$(dirname "$src")" && pwd)/$(basename "$src")"
name="$(basename "${src%.c}")"
[ -f "$events" ] || { echo "interact.sh: no such events file: $events" >&2; exit 2; }
events="$(cd "$(dirname "$events")" && pwd)/$(basename "$events")"

if [ -z "$out" ]; then
    if [ "$driver" = llvmpipe ]; then out="$repo/tests/ref"; else out="$repo/target/mesa-reference/$driver"; fi
fi
mkdir -p "$out"
out="$(cd "$out" && pwd)"
[ -n "$trace_out" ] || trace_out="$repo/target/mesa-reference/$name.trace"
mkdir -p "$(dirname "$trace_out")"
trace_out="$(cd "$(dirname "$trace_out")" && pwd)/$(basename "$trace_out")"

# Re-run this script inside a private X server (never a display the caller happens to have).
if [ -z "${SOFTGL_REF_IN_XVFB:-}" ]; then
    for tool in xvfb-run Xvfb cc xdotool; do
        command -v "$tool" >/dev/null || {
            echo "interact.sh: $tool is missing (apt-get install xvfb xauth xdotool build-essential)" >&2
            exit 2
        }
    done
    args=(--driver "$driver" --out "$out" --trace "$trace_out" --settle "$settle_ms")
    [ "$keep" = 1 ] && args+=(--keep)
    SOFTGL_REF_IN_XVFB=1 exec xvfb-run -a -s "-screen 0 1280x1024x24 -nolisten tcp" \
        bash "$0" "${args[@]}" "$src" "$events"
fi

build="$repo/target/mesa-reference/interact-build"
rm -rf "$build"
mkdir -p "$build"
pid=""
cleanup() {
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then kill "$pid" 2>/dev/null || true; fi
    [ "$keep" = 1 ] || rm -rf "$build"
}
trap cleanup EXIT

shim_so="$build/capture_shim.so"
cc -shared -fPIC -O2 -Wall "$here/capture_shim.c" -o "$shim_so" -ldl -lz -lGL -lglut
exe="$build/$name"
cc -w -O1 "$src" -o "$exe" -I"$here/shim" -lglut -lGLU -lGL -lm

export LIBGL_ALWAYS_SOFTWARE=1
export GALLIUM_DRIVER="$driver"
unset MESA_GL_VERSION_OVERRIDE SOFTGL_CAPTURE_FRAME || true

stream="$build/frame.png"
trace="$build/trace.log"
log="$build/$name.log"
: >"$trace"

die() {
    echo "interact.sh: $*" >&2
    if [ -s "$log" ]; then echo "--- program output:" >&2; sed 's/^/    /' "$log" >&2; fi
    exit 1
}
warn() { echo "interact.sh: warning: $*" >&2; }
now_ms() { date +%s%3N; }
note() { echo "# $*" >>"$trace"; }

( cd "$build" && SOFTGL_REF_STREAM="$stream" SOFTGL_REF_TRACE="$trace" LD_PRELOAD="$shim_so" \
    exec "$exe" ) >"$log" 2>&1 &
pid=$!

alive() { kill -0 "$pid" 2>/dev/null; }

# Waits until neither the frame count nor the trace has changed for settle_ms.
settle() {
    local start last="" cur t since
    start=$(now_ms)
    since=$start
    sleep 0.05
    while :; do
        alive || return 0
        cur="$(cat "$stream.count" 2>/dev/null || true)/$(stat -c %s "$trace")"
        t=$(now_ms)
        if [ "$cur" != "$last" ]; then last="$cur"; since=$t; fi
        [ $((t - since)) -ge "$settle_ms" ] && return 0
        [ $((t - start)) -le 20000 ] || { warn "the program did not settle within 20 s"; return 0; }
        sleep 0.03
    done
}

# The first frame, and the window.
t0=$(now_ms)
until [ -s "$stream.window" ] && [ -s "$stream.count" ]; do
    alive || die "$name exited before showing a frame"
    [ $(($(now_ms) - t0)) -le 20000 ] || die "no first frame from $name within 20 s"
    sleep 0.05
done
win="$(cat "$stream.window")"
settle
eval "$(xdotool getwindowgeometry --shell "$win")"
win_x=$X
win_y=$Y
echo "interact.sh: $name: window $win at $win_x,$win_y, ${WIDTH}x$HEIGHT, $GALLIUM_DRIVER"

px=""   # pointer position in window coordinates, once the script has put it there
py=""

# "shift+ctrl+x" -> mods "shift ctrl", rest "x"
split_mods() {
    local spec="$1"
    mods=()
    while [[ "$spec" =~ ^(shift|ctrl|alt)\+(.+)$ ]]; do
        mods+=("${BASH_REMATCH[1]}")
        spec="${BASH_REMATCH[2]}"
    done
    rest="$spec"
}

keysym_for_char() {
    case "$1" in
        space) echo space ;; esc) echo Escape ;; enter) echo Return ;; tab) echo Tab ;;
        backspace) echo BackSpace ;; delete) echo Delete ;;
        # keysyms on unshifted keys, so X adds no shift press the script did not ask for
        +) echo KP_Add ;; -) echo minus ;; '*') echo KP_Multiply ;; /) echo slash ;;
        .) echo period ;; ,) echo comma ;; =) echo equal ;; '[') echo bracketleft ;;
        ']') echo bracketright ;; "'") echo apostrophe ;; '`') echo grave ;;
        '\') echo backslash ;;
        [a-z0-9]) echo "$1" ;;
        [A-Z]) warn "key $1: X types it with shift (write key shift+$(echo "$1" | tr A-Z a-z))"
               echo "$1" ;;
        *) die "key: no X key for '$1'" ;;
    esac
}

keysym_for_special() {
    case "$1" in
        F[1-9]|F1[0-2]) echo "$1" ;;
        LEFT) echo Left ;; UP) echo Up ;; RIGHT) echo Right ;; DOWN) echo Down ;;
        PAGE_UP) echo Prior ;; PAGE_DOWN) echo Next ;; HOME) echo Home ;; END) echo End ;;
        INSERT) echo Insert ;;
        *) die "special: unknown key $1" ;;
    esac
}

xbutton() {
    case "$1" in left) echo 1 ;; middle) echo 2 ;; right) echo 3 ;; *) die "unknown button $1" ;; esac
}

need_pointer_inside() {
    [ -n "$px" ] || die "step '$1': the pointer is not in the window yet (X sends keys to the window under the pointer): add a 'move X Y' first"
}

# Puts the pointer at window coordinates (x, y) if it is not there already.
pointer_to() {
    local x="$1" y="$2" why="$3"
    if [ "$x" != "$px" ] || [ "$y" != "$py" ]; then
        [ -z "$px" ] || warn "$why: the pointer moves from $px,$py to $x,$y first (X reports that motion; add a 'move $x $y' step before it)"
        xdotool mousemove --window "$win" "$x" "$y"
        px=$x
        py=$y
        settle
    fi
}

visible_menus() { xdotool search --onlyvisible --name '^freeglut menu$' 2>/dev/null || true; }

# Waits for a visible menu window not in the list $1; sets mx my mw mh.
wait_new_menu() {
    local known="$1" t w
    t=$(now_ms)
    while :; do
        for w in $(visible_menus); do
            case " $known " in *" $w "*) continue ;; esac
            eval "$(xdotool getwindowgeometry --shell "$w")"
            mx=$X; my=$Y; mw=$WIDTH; mh=$HEIGHT; menu_win=$w
            return 0
        done
        [ $(($(now_ms) - t)) -le 5000 ] || die "menu: no pop-up menu appeared"
        sleep 0.03
    done
}

# freeglut 3.4 menus (fg_menu.c): a border of 2 px, items glutBitmapHeight(HELVETICA_18) + 2 =
# 25 px high, item i (from 1) spanning y = 2 + 25 (i - 1) .. 2 + 25 i in the menu window.
item_h=25
menu_border=2

# freeglut 3.4 on X11 does not select an item on the release of a press-drag-release unless
# the window is at the screen origin (fgCheckActiveMenu subtracts the menu's screen position
# from the window-relative pointer position), nor ever a submenu item that way (the release
# goes to the main window, whose active menu is the top one). A press inside an open menu
# always selects. So: press and release where the pointer is (the menu opens and stays open;
# freeglut tells the program nothing), move onto the item (hovering an item with a submenu
# opens it), press there (selects, the menu closes), move the pointer off the window and
# release there (a release over the window would reach the mouse callback as an UP event),
# then move the pointer back where it was (passive motion to the same spot).
play_menu() {
    local button="$1" path="$2" b known="" i n entries tx ty ox oy t
    need_pointer_inside "menu $button $path"
    b=$(xbutton "$button")
    ox=$px; oy=$py
    xdotool mousedown "$b"
    wait_new_menu ""
    xdotool mouseup "$b"
    if [ "$mx" != $((win_x + px)) ] || [ "$my" != $((win_y + py)) ]; then
        warn "menu: freeglut put the menu at $mx,$my, not at the pointer ($((win_x + px)),$((win_y + py))): it would not fit on the screen"
    fi
    IFS=. read -r -a items <<<"$path"
    n=${#items[@]}
    for ((i = 0; i < n; i++)); do
        entries=$(((mh - 2 * menu_border) / item_h))
        [ $(((mh - 2 * menu_border) % item_h)) -eq 0 ] || warn "menu: a ${mh}-pixel menu is not 2*$menu_border + k*$item_h high"
        [ "${items[i]}" -ge 1 ] && [ "${items[i]}" -le "$entries" ] || die "menu $path: the menu has $entries items"
        tx=$((mx + mw / 2))
        ty=$((my + menu_border + (items[i] - 1) * item_h + item_h / 2))
        known="$known $menu_win"
        sleep 0.05
        xdotool mousemove "$tx" "$ty"
        if [ $((i + 1)) -lt "$n" ]; then wait_new_menu "$known"; fi
    done
    sleep 0.1
    xdotool mousedown "$b"
    t=$(now_ms)
    while [ -n "$(visible_menus)" ]; do
        alive || return 0
        [ $(($(now_ms) - t)) -le 5000 ] || die "menu $path: the menu stayed open (an item with a submenu?)"
        sleep 0.03
    done
    settle
    xdotool mousemove 1279 1023 mouseup "$b"
    sleep 0.1
    note "(interact.sh: pointer back to $ox $oy after the menu)"
    xdotool mousemove --window "$win" "$ox" "$oy"
    px=$ox; py=$oy
}

# Read the steps.
steps=()
while IFS= read -r line || [ -n "$line" ]; do
    case "$line" in ''|[[:space:]]*'#'*|'#'*) continue ;; esac
    IFS=';' read -r -a parts <<<"$line"
    for p in "${parts[@]}"; do
        p="$(echo "$p" | sed 's/^[[:space:]]*//; s/[[:space:]]*$//')"
        [ -n "$p" ] && steps+=("$p")
    done
done <"$events"

captures=0
quit=0
for step in "${steps[@]}"; do
    alive || die "$name exited before step '$step'"
    read -r -a w <<<"$step"
    note "$step"
    case "${w[0]}" in
        key)
            need_pointer_inside "$step"
            split_mods "${w[1]}"
            sym=$(keysym_for_char "$rest")
            combo="$(printf '%s+' ${mods[@]+"${mods[@]}"})$sym"
            xdotool key "$combo"
            ;;
        special)
            need_pointer_inside "$step"
            split_mods "${w[1]}"
            sym=$(keysym_for_special "$rest")
            xdotool key "$(printf '%s+' ${mods[@]+"${mods[@]}"})$sym"
            ;;
        press|release|click)
            split_mods "${w[1]}"
            b=$(xbutton "$rest")
            pointer_to "${w[2]}" "${w[3]}" "$step"
            down=(); up=()
            for m in ${mods[@]+"${mods[@]}"}; do down+=(keydown "$m"); up+=(keyup "$m"); done
            case "${w[0]}" in press) act=mousedown ;; release) act=mouseup ;; click) act=click ;; esac
            xdotool ${down[@]+"${down[@]}"} "$act" "$b" ${up[@]+"${up[@]}"}
            ;;
        wheel)
            case "${w[1]}" in up) b=4 ;; down) b=5 ;; *) die "wheel up|down X Y: '$step'" ;; esac
            pointer_to "${w[2]}" "${w[3]}" "$step"
            xdotool click "$b"
            ;;
        move)
            if [ "${w[1]}" = "$px" ] && [ "${w[2]}" = "$py" ]; then
                warn "'$step': the pointer is already there; X reports no motion"
            fi
            xdotool mousemove --window "$win" "${w[1]}" "${w[2]}"
            px=${w[1]}; py=${w[2]}
            ;;
        menu)
            play_menu "${w[1]}" "${w[2]}"
            ;;
        reshape)
            xdotool windowsize "$win" "${w[1]}" "${w[2]}"
            ;;
        idle)
            sleep "$(awk -v n="${w[1]}" 'BEGIN { print n * 0.02 }')"
            ;;
        wait)
            sleep "$(awk -v n="${w[1]}" 'BEGIN { print n / 1000 }')"
            ;;
        capture)
            settle
            [ -s "$stream" ] || die "capture: no frame yet"
            dest="$out/$(basename "${w[1]}")"
            cp "$stream" "$dest.tmp" && mv "$dest.tmp" "$dest"
            captures=$((captures + 1))
            echo "interact.sh: $step -> ${dest#$repo/} (frame $(cut -d' ' -f1 "$stream.count"), $(cut -d' ' -f2 "$stream.count"))"
            ;;
        quit)
            quit=1
            break
            ;;
        *)
            die "unknown step '$step'"
            ;;
    esac
    settle
done

alive || [ "$quit" = 1 ] || warn "$name exited during the script"
cp "$trace" "$trace_out"
echo "interact.sh: $captures captures; callback trace in ${trace_out#$repo/}"
