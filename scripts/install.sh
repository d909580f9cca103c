#!/usr/bin/env bash
# Installs softgl like a system library, or removes such an install.
#
#   scripts/install.sh [--no-build] PREFIX        build (if needed) and install into PREFIX
#   scripts/install.sh --uninstall PREFIX         remove what an install into PREFIX put there
#   DESTDIR=/stage scripts/install.sh /usr        stage for a package: files go to
#                                                 /stage/usr, but refer to /usr
#
# What goes where (PREFIX/...):
#   lib/libsoftgl.so, lib/libsoftgl.a         the library (GL, GLU, GLUT, softgl's offscreen API)
#   lib/softgl/libGL.so.1 ... libOpenGL.so.0  drop-in names, symlinks to ../libsoftgl.so, with
#   lib/softgl/libGL.so, libGLU.so, ...       the unversioned names for linking with -lGL etc.
#                                             (a separate folder: opting in is pointing
#                                             LD_LIBRARY_PATH or -L there, so installing into
#                                             /usr/local does not replace the system's GL)
#   include/softgl/                           every header of include/ (GL/gl.h, gl/glut.h,
#                                             GLUT/glut.h, OpenGL/gl.h, softgl.h, ...), beside
#                                             rather than over the system's headers
#   lib/pkgconfig/softgl.pc                   pkg-config --cflags --libs softgl
#   lib/softgl/pkgconfig/{gl,glu,glut,osmesa}.pc
#                                             the system's names, giving softgl's flags to
#                                             whoever puts this folder in PKG_CONFIG_PATH
#   lib/cmake/softgl/softglConfig*.cmake      find_package(softgl): softgl::softgl, softgl::GL,
#                                             softgl::GLU, softgl::GLUT, softgl::OSMesa
#   share/softgl/install-manifest.txt         what was installed; --uninstall removes exactly
#                                             that (and the folders it created, when empty)
#
# The library is built with `cargo build --release --lib` first unless it is already built and
# newer than the sources (--no-build: never build). The target folder is $CARGO_TARGET_DIR or
# target/ in the repository.
set -euo pipefail

me="scripts/install.sh"
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

die() {
  echo "$me: $*" >&2
  exit 1
}

usage() {
  cat >&2 <<EOF
usage: $me [--no-build] PREFIX
       $me --uninstall PREFIX
  DESTDIR (environment) stages the install under \$DESTDIR\$PREFIX.
EOF
  exit 2
}

build=1
uninstall=0
prefix=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --no-build) build=0 ;;
    --uninstall) uninstall=1 ;;
    -h | --help) usage ;;
    -*) echo "$me: unknown option $1" >&2; usage ;;
    *)
      [[ -z "$prefix" ]] || { echo "$me: more than one PREFIX ($prefix, $1)" >&2; usage; }
      prefix="$1"
      ;;
  esac
  shift
done
[[ -n "$prefix" ]] || { echo "$me: no PREFIX given" >&2; usage; }

destdir="${DESTDIR:-}"
if [[ "$prefix" != /* ]]; then
  # The installed files name the prefix (pkg-config), so it must be absolute.
  [[ -z "$destdir" ]] || die "PREFIX must be absolute with DESTDIR (got $prefix)"
  prefix="$(pwd)/$prefix"
fi
# Tidy: no "//", no trailing slash (but keep "/").
while [[ "$prefix" == *//* ]]; do prefix="${prefix//\/\//\/}"; done
[[ "$prefix" == / ]] || prefix="${prefix%/}"
root="${destdir%/}$prefix" # where the files go
[[ "$prefix" == / ]] && root="${destdir%/}"
[[ -n "$root" ]] || root=/

manifest_rel="share/softgl/install-manifest.txt"
manifest="$root/$manifest_rel"

# ---- the manifest ----------------------------------------------------------------------
# One entry per line: "file PATH", "link PATH" or "dir PATH", PATH relative to the prefix.
# Folders are listed only when this install created them.

# Checks a path read from a manifest is one of ours: relative, no "..".
safe_rel() {
  case "$1" in
    "" | /* | .. | ../* | */.. | */../*) return 1 ;;
  esac
  return 0
}

# Removes the files and links a manifest lists; with "dirs", also its empty folders.
remove_listed() {
  local list="$1" what="$2" kind rel
  while read -r kind rel; do
    safe_rel "$rel" || die "$list: refusing the entry '$kind $rel'"
    case "$kind" in
      file | link) rm -f -- "$root/$rel" ;;
      dir) ;;
      *) die "$list: unknown entry '$kind $rel'" ;;
    esac
  done <"$list"
  [[ "$what" == dirs ]] || return 0
  # Deepest first; only empty ones (anything foreign keeps its folder).
  grep '^dir ' "$list" | cut -d' ' -f2- | awk '{ print length($0) " " $0 }' | sort -rn |
    cut -d' ' -f2- | while read -r rel; do
    [[ "$rel" != . ]] || rel=""
    if [[ -d "$root/$rel" ]]; then rmdir -- "$root/$rel" 2>/dev/null || true; fi
  done
}

if [[ $uninstall -eq 1 ]]; then
  [[ -f "$manifest" ]] || die "nothing to uninstall: no softgl install in $root (no $manifest_rel)"
  [[ -w "$manifest" && -w "$(dirname "$manifest")" ]] || die "$root is not writable (try sudo)"
  n=$(grep -c -E '^(file|link) ' "$manifest" || true)
  # The manifest and its folders go last, so an interrupted uninstall can be run again.
  tmp=$(mktemp)
  trap 'rm -f "$tmp"' EXIT
  cp "$manifest" "$tmp"
  remove_listed "$tmp" files
  rm -f -- "$manifest"
  remove_listed "$tmp" dirs
  echo "$me: removed softgl ($n files and links) from $root"
  exit 0
fi

# ---- the library -----------------------------------------------------------------------
target="${CARGO_TARGET_DIR:-$repo/target}"
[[ "$target" == /* ]] || target="$(pwd)/$target"
release="$target/release"
so="$release/libsoftgl.so"
a="$release/libsoftgl.a"

up_to_date() {
  [[ -f "$so" && -f "$a" ]] || return 1
  local f
  for f in "$so" "$a"; do
    [[ -z $(cd "$repo" && find src build.rs Cargo.toml Cargo.lock cbindgen.toml -newer "$f" -print -quit 2>/dev/null) ]] ||
      return 1
  done
}

if [[ $build -eq 1 ]] && ! up_to_date; then
  # Under sudo, a build would leave root's files in the user's target folder.
  if [[ $(id -u) -eq 0 && -n "${SUDO_USER:-}" ]]; then
    die "$so is missing or older than the sources: build it as $SUDO_USER first (cargo build --release), then install (or pass --no-build to install what is built)"
  fi
  command -v "${CARGO:-cargo}" >/dev/null || die "cargo not found (needed to build; or build first and use --no-build)"
  echo "$me: building: cargo build --release --lib" >&2
  (cd "$repo" && CARGO_TARGET_DIR="$target" "${CARGO:-cargo}" build --release --lib) ||
    die "cargo build --release failed"
fi
[[ -f "$so" ]] || die "$so is missing: build with cargo build --release (or drop --no-build)"
[[ -f "$a" ]] || die "$a is missing: build with cargo build --release (or drop --no-build)"

version=$(sed -n 's/^version *= *"\([^"]*\)".*/\1/p' "$repo/Cargo.toml" | head -1)
[[ -n "$version" ]] || die "no version in $repo/Cargo.toml"
# The library's SONAME, if it has one (what programs linked to it will ask for).
soname=""
if command -v readelf >/dev/null; then
  soname=$(readelf -d "$so" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
fi

# ---- checks ------------------------------------------------------------------------------
# The nearest existing folder on the way to $root must be a writable folder.
probe="$root"
while [[ ! -e "$probe" ]]; do probe=$(dirname "$probe"); done
[[ -d "$probe" ]] || die "cannot install into $root: $probe is not a folder"
[[ -w "$probe" ]] || die "cannot install into $root: $probe is not writable (try sudo, or another PREFIX)"

# ---- installing --------------------------------------------------------------------------
old=""
if [[ -f "$manifest" ]]; then
  # A re-install: what the last one put here goes first (so nothing stale stays), but the
  # folders it created stay listed as ours.
  old=$(mktemp)
  cp "$manifest" "$old"
  remove_listed "$old" files
  rm -f -- "$manifest"
fi
new=$(mktemp)
trap 'rm -f "$new" ${old:+"$old"}' EXIT
[[ -z "$old" ]] || grep '^dir ' "$old" >>"$new" || true

# mkdir -p, listing each folder it creates.
mkdirs() {
  local rel="$1"
  [[ -d "$root/$rel" ]] && return 0
  local parent
  parent=$(dirname "$rel")
  [[ "$parent" == . || "$parent" == / ]] || mkdirs "$parent"
  mkdir -- "$root/$rel" || die "cannot create $root/$rel"
  grep -qxF "dir $rel" "$new" || echo "dir $rel" >>"$new"
}

# put MODE SOURCE REL: installs a file at PREFIX/REL.
put() {
  local mode="$1" src="$2" rel="$3"
  mkdirs "$(dirname "$rel")"
  rm -f -- "$root/$rel"
  install -m "$mode" -- "$src" "$root/$rel" || die "cannot write $root/$rel"
  echo "file $rel" >>"$new"
}

# link TARGET REL: a symlink PREFIX/REL -> TARGET.
link() {
  local to="$1" rel="$2"
  mkdirs "$(dirname "$rel")"
  rm -f -- "$root/$rel"
  ln -s -- "$to" "$root/$rel" || die "cannot write $root/$rel"
  echo "link $rel" >>"$new"
}

# write REL: installs standard input as a text file at PREFIX/REL.
write() {
  local rel="$1" tmp
  tmp=$(mktemp)
  cat >"$tmp"
  put 644 "$tmp" "$rel"
  rm -f "$tmp"
}

if [[ ! -d "$root" ]]; then
  mkdir -p -- "$root" || die "cannot create $root"
  grep -qxF "dir ." "$new" || echo "dir ." >>"$new"
fi

put 755 "$so" lib/libsoftgl.so
put 644 "$a" lib/libsoftgl.a
if [[ -n "$soname" && "$soname" != libsoftgl.so ]]; then
  link libsoftgl.so "lib/$soname"
fi
for name in libGL.so.1 libGLU.so.1 libglut.so.3 libglut.so.3.12 libOSMesa.so.8 libOpenGL.so.0 \
  libGL.so libGLU.so libglut.so libOSMesa.so libOpenGL.so; do
  link ../libsoftgl.so "lib/softgl/$name"
done

# Headers: all of include/, files and links alike.
while IFS= read -r -d '' f; do
  rel="include/softgl/${f#./}"
  if [[ -L "$repo/include/$f" ]]; then
    link "$(readlink "$repo/include/$f")" "$rel"
  else
    put 644 "$repo/include/$f" "$rel"
  fi
done < <(cd "$repo/include" && find . \( -type f -o -type l \) -print0 | sort -z)

# What a static link to libsoftgl.a needs besides (rustc --print native-static-libs).
static_libs="-lgcc_s -lutil -lrt -lpthread -lm -ldl -lc"

write lib/pkgconfig/softgl.pc <<EOF
prefix=$prefix
exec_prefix=\${prefix}
libdir=\${exec_prefix}/lib
includedir=\${prefix}/include
# The drop-in names (libGL.so.1, libglut.so.3, ...) and the alternative gl.pc, glu.pc,
# glut.pc and osmesa.pc (put \${dropindir}/pkgconfig in PKG_CONFIG_PATH to use them).
dropindir=\${libdir}/softgl

Name: softgl
Description: A software OpenGL 1.x (fixed-function), GLU and GLUT, with a C ABI and headless capture
Version: $version
Libs: -L\${libdir} -lsoftgl
Libs.private: $static_libs
Cflags: -I\${includedir}/softgl
EOF

# The alternatives keep the system's names, Name and Version fields (Debian's Mesa,
# libglvnd and freeglut: gl 1.2, glu 9.0.2 = GLU 1.3, glut 3.4.0 = freeglut's libglut.so.3,
# osmesa 8.0.0 = libOSMesa.so.8), and their variables' meaning: includedir is the folder
# holding GL/, libdir the one holding the library linked.
alt_pc() {
  local file="$1" name="$2" desc="$3" ver="$4"
  write "lib/softgl/pkgconfig/$file.pc" <<EOF
prefix=$prefix
exec_prefix=\${prefix}
libdir=\${exec_prefix}/lib
includedir=\${prefix}/include/softgl
softgl_version=$version

Name: $name
Description: $desc (softgl $version, in place of the system's)
Version: $ver
Libs: -L\${libdir} -lsoftgl
Libs.private: $static_libs
Cflags: -I\${includedir}
EOF
}
alt_pc gl GL "Legacy OpenGL library and headers" 1.2
alt_pc glu glu "OpenGL Utility Library" 9.0.2
alt_pc glut glut "GLUT library (freeglut's API)" 3.4.0
alt_pc osmesa osmesa "Off-screen Rendering Library" 8.0.0

# CMake: without a SONAME, linking by full path would record the full path in programs,
# so CMake is told to link with -L/-l instead (IMPORTED_NO_SONAME).
if [[ -n "$soname" ]]; then
  soname_prop="IMPORTED_SONAME \"$soname\""
else
  soname_prop="IMPORTED_NO_SONAME TRUE"
fi
write lib/cmake/softgl/softglConfig.cmake <<EOF
# find_package(softgl) for softgl $version, installed by scripts/install.sh.
#
# Imported targets, all the one shared library libsoftgl.so (with its include folder and m):
#   softgl::softgl   everything: GL, GLU, GLUT and softgl's offscreen API (softgl.h)
#   softgl::GL  softgl::GLU  softgl::GLUT  softgl::OSMesa   the same, by API
# Variables: softgl_VERSION, softgl_INCLUDE_DIRS, softgl_LIBRARIES, softgl_DROPIN_DIR (the
# folder of the drop-in names libGL.so.1, libglut.so.3, ...).
#
# Relocatable: the prefix is found from this file's own location (PREFIX/lib/cmake/softgl).

get_filename_component(_softgl_prefix "\${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)

set(softgl_VERSION "$version")
set(softgl_INCLUDE_DIRS "\${_softgl_prefix}/include/softgl")
set(softgl_LIBRARY "\${_softgl_prefix}/lib/libsoftgl.so")
set(softgl_LIBRARIES softgl::softgl)
set(softgl_DROPIN_DIR "\${_softgl_prefix}/lib/softgl")

if(NOT EXISTS "\${softgl_LIBRARY}" OR NOT EXISTS "\${softgl_INCLUDE_DIRS}/GL/gl.h")
  set(softgl_FOUND FALSE)
  set(softgl_NOT_FOUND_MESSAGE "softgl's files are missing under \${_softgl_prefix}")
  return()
endif()

if(NOT TARGET softgl::softgl)
  add_library(softgl::softgl SHARED IMPORTED)
  set_target_properties(softgl::softgl PROPERTIES
    IMPORTED_LOCATION "\${softgl_LIBRARY}"
    $soname_prop
    INTERFACE_INCLUDE_DIRECTORIES "\${softgl_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES m)
  foreach(_softgl_api GL GLU GLUT OSMesa)
    add_library(softgl::\${_softgl_api} INTERFACE IMPORTED)
    set_target_properties(softgl::\${_softgl_api} PROPERTIES
      INTERFACE_LINK_LIBRARIES softgl::softgl)
  endforeach()
  unset(_softgl_api)
endif()

set(softgl_FOUND TRUE)
unset(_softgl_prefix)
EOF

write lib/cmake/softgl/softglConfigVersion.cmake <<EOF
# The version of softgl installed here ($version). Compatible with a request for the same
# major version (for 0.x: the same major and minor) no newer than it.
set(PACKAGE_VERSION "$version")
if(PACKAGE_FIND_VERSION VERSION_GREATER PACKAGE_VERSION)
  set(PACKAGE_VERSION_COMPATIBLE FALSE)
else()
  string(REGEX MATCH "^([0-9]+)\\\\.([0-9]+)" _softgl_mm "\${PACKAGE_VERSION}")
  set(_softgl_major "\${CMAKE_MATCH_1}")
  set(_softgl_minor "\${CMAKE_MATCH_2}")
  if(NOT PACKAGE_FIND_VERSION_MAJOR STREQUAL _softgl_major)
    set(PACKAGE_VERSION_COMPATIBLE FALSE)
  elseif(_softgl_major STREQUAL "0" AND NOT PACKAGE_FIND_VERSION_MINOR STREQUAL _softgl_minor
         AND NOT "\${PACKAGE_FIND_VERSION_COUNT}" LESS 2)
    set(PACKAGE_VERSION_COMPATIBLE FALSE)
  else()
    set(PACKAGE_VERSION_COMPATIBLE TRUE)
    if(PACKAGE_FIND_VERSION STREQUAL PACKAGE_VERSION)
      set(PACKAGE_VERSION_EXACT TRUE)
    endif()
  endif()
  unset(_softgl_mm)
  unset(_softgl_major)
  unset(_softgl_minor)
endif()
# A 64-bit library: not for a 32-bit build.
if(CMAKE_SIZEOF_VOID_P AND NOT CMAKE_SIZEOF_VOID_P STREQUAL "8")
  set(PACKAGE_VERSION "\${PACKAGE_VERSION} (64-bit)")
  set(PACKAGE_VERSION_UNSUITABLE TRUE)
endif()
EOF

# The manifest lists itself, so that uninstalling removes it like the rest.
mkdirs "$(dirname "$manifest_rel")"
echo "file $manifest_rel" >>"$new"
install -m 644 -- "$new" "$manifest" || die "cannot write $manifest"
n=$(grep -c -E '^(file|link) ' "$manifest")
echo "$me: installed softgl $version into $root ($n files and links; list in $manifest_rel)"
