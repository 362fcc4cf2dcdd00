#!/usr/bin/env bash
# Builds Simbody 3.7 from Debian's source package, in Release (NDEBUG), libraries only, with the patches in
# patches/ (their series order), and installs it into PREFIX. setup.sh calls it; by hand:
#   deps/simbody/build.sh [PREFIX=/opt/gripperlab/simbody]
# Why: Debian's libsimbody-dev is configured with CMake build type None, so NDEBUG is not defined and every
# debug downcast and index check stays in; the project compiles against a Release Simbody instead.
#
# PREFIX holds gripperlab-stamp.txt: the source version, the build options, the patches' hashes and the compiler.
# When it matches what this script would build, nothing is done (a second run takes a second). Otherwise the
# library is rebuilt in a temporary folder and the new prefix replaces the old one by rename, so a killed build
# leaves either the old prefix or none, never half of one.
# Needs (setup.sh installs them): dpkg-dev, cmake, g++, liblapack-dev, libblas-dev, and a deb-src entry for
# bookworm main, which ensure_deb_src adds beside the machine's deb entries when apt knows no simbody source.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
prefix=${1:-/opt/gripperlab/simbody}
jobs=$(nproc 2>/dev/null || echo 2)
sudo=()
[[ $(id -u) -ne 0 ]] && sudo=(sudo)

# The build options; every one is part of the stamp.
cmake_options=(
  -DCMAKE_BUILD_TYPE=Release        # Simbody's Release flags: -DNDEBUG -O2
  -DBUILD_EXAMPLES=OFF -DBUILD_TESTING=OFF -DBUILD_VISUALIZER=OFF -DINSTALL_DOCS=OFF
  -DBUILD_DYNAMIC_LIBRARIES=ON -DBUILD_STATIC_LIBRARIES=OFF
  -DCMAKE_INSTALL_LIBDIR=lib
  -DSIMBODY_VISUALIZER_INSTALL_DIR="$prefix/libexec/simbody"  # Debian's 0001 patch requires it to be set
)

# Adds deb-src entries for bookworm main, copied from the machine's own deb entries (their URIs and keys), when apt
# has no source record for simbody yet.
ensure_deb_src() {
  if apt-cache showsrc simbody 2>/dev/null | grep -q '^Package: simbody'; then return; fi
  local list=/etc/apt/sources.list.d/gripperlab-deb-src.sources
  echo "simbody: adding deb-src entries for bookworm main ($list)"
  {
    # deb822 files: each stanza of Types deb whose Suites include bookworm, as a deb-src stanza for bookworm main.
    for f in /etc/apt/sources.list.d/*.sources; do
      [[ -f $f && $f != "$list" ]] || continue
      awk 'function flush() {
             if (types ~ /(^| )deb( |$)/ && (" " suites " ") ~ / bookworm /)
               printf "Types: deb-src\nURIs: %s\nSuites: bookworm\nComponents: main\n%s\n", uris, (key ? "Signed-By: " key "\n" : "")
             types = uris = suites = key = ""
           }
           /^[ \t]*$/ { flush(); next }
           /^Types:/ { sub(/^Types:[ \t]*/, ""); types = $0 }
           /^URIs:/ { sub(/^URIs:[ \t]*/, ""); uris = $0 }
           /^Suites:/ { sub(/^Suites:[ \t]*/, ""); suites = $0 }
           /^Signed-By:/ { sub(/^Signed-By:[ \t]*/, ""); key = $0 }
           END { flush() }' "$f"
    done
    # One-line files: "deb [options] URI bookworm components" becomes a deb-src stanza for bookworm main.
    for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
      [[ -f $f ]] || continue
      awk '$1 == "deb" { i = 2; if ($2 ~ /^\[/) { while ($i !~ /\]$/) i++; i++ }
                         if ($(i + 1) == "bookworm") printf "Types: deb-src\nURIs: %s\nSuites: bookworm\nComponents: main\n\n", $i }' "$f"
    done
  } | "${sudo[@]}" tee "$list" >/dev/null
  [[ -s $list ]] || { echo "simbody: no deb entry for bookworm found to copy as deb-src; add one by hand" >&2; exit 1; }
  "${sudo[@]}" apt-get update -q
}

ensure_deb_src
version=$(apt-cache showsrc simbody | awk '/^Version:/ {print $2}' | sort -V | tail -1)
[[ $version == 3.7+* ]] || { echo "simbody: source version $version found; the patches in $here/patches are for 3.7" >&2; exit 1; }
stamp=$(
  echo "simbody $version"
  echo "options ${cmake_options[*]}"
  (cd "$here/patches" && sha256sum $(cat series))
  g++ --version | head -1
)
if [[ -f $prefix/gripperlab-stamp.txt && $(cat "$prefix/gripperlab-stamp.txt") == "$stamp" ]]; then
  echo "simbody: $prefix is up to date (simbody $version, Release)"
  exit 0
fi

echo "simbody: building $version in Release into $prefix (about 6 minutes on 2 cores)"
work=$(mktemp -d /tmp/gripperlab-simbody.XXXXXX)
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source -q "simbody=$version" >source.log 2>&1) || { cat "$work/source.log" >&2; exit 1; }
src=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'simbody-*')
while read -r p; do
  [[ -n $p ]] && patch -d "$src" -p1 --quiet --forward <"$here/patches/$p"
done <"$here/patches/series"
stage="$prefix.new"
"${sudo[@]}" rm -rf "$stage"
cmake -S "$src" -B "$work/build" -DCMAKE_INSTALL_PREFIX="$prefix" "${cmake_options[@]}" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log" >&2; exit 1; }
cmake --build "$work/build" -j "$jobs" >"$work/build.log" 2>&1 || { tail -50 "$work/build.log" >&2; exit 1; }
# Installed into the stage with DESTDIR; the libraries' install names and config files still say $prefix.
"${sudo[@]}" env DESTDIR="$stage.root" cmake --install "$work/build" >/dev/null
"${sudo[@]}" mv "$stage.root$prefix" "$stage"
"${sudo[@]}" rm -rf "$stage.root"
echo "$stamp" | "${sudo[@]}" tee "$stage/gripperlab-stamp.txt" >/dev/null
"${sudo[@]}" rm -rf "$prefix.old"
[[ -d $prefix ]] && "${sudo[@]}" mv "$prefix" "$prefix.old"
"${sudo[@]}" mv "$stage" "$prefix"
"${sudo[@]}" rm -rf "$prefix.old"
echo "simbody: installed into $prefix"
