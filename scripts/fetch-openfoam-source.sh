#!/bin/sh
# Prepare the OpenFOAM v1912 headers that Debian's libopenfoam was built from, inside the build
# tree (docs/dependencies.md#openfoam-headers-from-the-source-package): Debian ships the
# libraries but no headers.
#   scripts/fetch-openfoam-source.sh BUILD_DIR [LIBOPENFOAM_VERSION]
# BUILD_DIR (e.g. build/openfoam-src) receives
#   download/    the source package as apt fetched it (kept: a re-run downloads nothing)
#   openfoam/    src/, wmake/, META-INFO/, applications/solvers/ with wmake's lnInclude folders
#   .prepared    stamp "openfoam <source version>", written last
# LIBOPENFOAM_VERSION defaults to the installed libopenfoam; its source version (without a
# binNMU suffix +bN) is the one fetched. The machine's apt configuration is only read: the
# mirrors come from /etc/apt/sources.list.d/debian.sources (RFB_DEBIAN_SOURCES overrides the
# file) and apt runs on private lists and cache under BUILD_DIR, removed afterwards.
set -eu

script=${0##*/}
die() { echo "$script: error: $*" >&2; exit 1; }
say() { echo "$script: $*"; }

[ $# -ge 1 ] && [ $# -le 2 ] || die "usage: $script BUILD_DIR [LIBOPENFOAM_VERSION]"
mkdir -p "$1" || die "cannot create $1"
dest=$(cd "$1" && pwd)

if [ $# -eq 2 ]; then
  package_version=$2
else
  package_version=$(dpkg-query -W -f='${Version}' libopenfoam 2>/dev/null) ||
    die "libopenfoam is not installed (apt-get install openfoam libopenfoam) and no version given"
fi
source_version=$(echo "$package_version" | sed 's/+b[0-9]*$//')   # binNMUs share the source
upstream_version=$(echo "$source_version" | sed 's/^[0-9]*://; s/-[^-]*$//')
stamp="$dest/.prepared"
stamp_text="openfoam $source_version"

if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$stamp_text" ] &&
   [ -d "$dest/openfoam/src/OpenFOAM/lnInclude" ]; then
  say "OpenFOAM $source_version sources already prepared in $dest/openfoam"
  exit 0
fi
rm -f "$stamp"
# Private apt state (it names the mirror) and a half-built tree never outlive the script.
trap 'rm -rf "$dest/apt" "$dest/openfoam.tmp"' EXIT
trap 'exit 130' INT TERM

need() {  # need PROGRAM DEBIAN_PACKAGE
  command -v "$1" >/dev/null 2>&1 || die "'$1' not found: apt-get install $2 (or run scripts/setup.sh)"
}
need apt-get apt
need tar tar
need bzip2 bzip2
need xz xz-utils
need patch patch
need sha256sum coreutils

download="$dest/download"
mkdir -p "$download"

# The .dsc names the orig tarball and its sha256; apt checked the .dsc against the signed
# Sources index when it downloaded it, so a download that matches it needs no second fetch.
dsc="$download/openfoam_${source_version#*:}.dsc"
dsc_field() { sed -n "s/^$1: *//p" "$dsc" | head -n 1; }
downloads_complete() {
  [ -f "$dsc" ] || return 1
  sed -n '/^Checksums-Sha256:/,/^[^ ]/p' "$dsc" | sed -n 's/^ \([0-9a-f]\{64\}\) [0-9]* \(.*\)$/\1  \2/p' \
    > "$download/SHA256SUMS"
  [ -s "$download/SHA256SUMS" ] || return 1
  (cd "$download" && sha256sum --quiet --check SHA256SUMS >/dev/null 2>&1)
}

# One deb-src line per URI and suite of every enabled deb entry the machine already uses.
private_source_list() {
  sources=${RFB_DEBIAN_SOURCES:-/etc/apt/sources.list.d/debian.sources}
  if [ -f "$sources" ]; then
    awk '
      function flush(  n, m, i, j, U, S, opt) {
        if (types ~ /(^|[[:blank:]])deb([[:blank:]]|$)/ && enabled != "no" && uris != "" && suites != "") {
          opt = ""
          if (signed ~ /^\//) { gsub(/[[:blank:]]+/, ",", signed); opt = " [signed-by=" signed "]" }
          n = split(uris, U, /[[:blank:]]+/); m = split(suites, S, /[[:blank:]]+/)
          for (i = 1; i <= n; i++) for (j = 1; j <= m; j++)
            print "deb-src" opt " " U[i] " " S[j] (comps == "" ? "" : " " comps)
        }
        types = uris = suites = comps = enabled = signed = ""
      }
      /^[[:blank:]]*#/ { next }
      /^[[:blank:]]*$/ { flush(); next }
      /^[[:blank:]]/   { next }                  # continuation line, e.g. an inline Signed-By key
      {
        key = tolower(substr($0, 1, index($0, ":") - 1)); value = substr($0, index($0, ":") + 1)
        gsub(/^[[:blank:]]+|[[:blank:]]+$/, "", value)
        if (key == "types") types = value;  else if (key == "uris") uris = value
        else if (key == "suites") suites = value; else if (key == "components") comps = value
        else if (key == "enabled") enabled = tolower(value); else if (key == "signed-by") signed = value
      }
      END { flush() }' "$sources"
  elif [ -f /etc/apt/sources.list ]; then
    sed -n 's/^[[:blank:]]*deb[[:blank:]]\+/deb-src /p' /etc/apt/sources.list
  fi
}

fetch_source_package() {
  apt_dir="$dest/apt"
  rm -rf "$apt_dir"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial"
  private_source_list > "$apt_dir/sources.list"
  [ -s "$apt_dir/sources.list" ] ||
    die "no Debian mirror found in ${RFB_DEBIAN_SOURCES:-/etc/apt/sources.list.d/debian.sources}"
  set -- -q -o Dir::Etc::SourceList="$apt_dir/sources.list" -o Dir::Etc::SourceParts=/nonexistent \
         -o Dir::State::Lists="$apt_dir/lists" -o Dir::Cache="$apt_dir/cache" \
         -o APT::Sandbox::User=root
  say "fetching the source index from: $(awk '{printf "%s%s", sep, $0; sep="; "}' "$apt_dir/sources.list")"
  apt-get "$@" update > "$apt_dir/update.log" 2>&1 || {
    cat "$apt_dir/update.log" >&2; die "apt-get update of the private deb-src list failed (no network?)"; }
  # apt-get update exits 0 when indexes fail to download; the source look-up below then fails.
  if grep -q '^E: ' "$apt_dir/update.log"; then
    cat "$apt_dir/update.log" >&2; die "apt-get update of the private deb-src list failed"
  fi
  grep '^W: ' "$apt_dir/update.log" | sed "s/^/$script: warning: apt: /" >&2 || true
  say "downloading source package openfoam=$source_version"
  (cd "$download" && apt-get "$@" source --download-only "openfoam=$source_version") ||
    die "apt-get source openfoam=$source_version failed (version gone from the archive, or no network)"
}

if downloads_complete; then
  say "source package openfoam $source_version already downloaded"
else
  fetch_source_package
  downloads_complete || die "downloaded files do not match the checksums of $dsc"
fi

dsc_version=$(dsc_field Version)
[ "$dsc_version" = "$source_version" ] ||
  die "$dsc has Version $dsc_version, expected $source_version"
orig=$(awk '{print $2}' "$download/SHA256SUMS" | grep "^openfoam_${upstream_version}\.orig\.tar\.bz2$") ||
  die "$dsc names no orig tarball openfoam_${upstream_version}.orig.tar.bz2"
debian_tar=$(awk '{print $2}' "$download/SHA256SUMS" | grep '\.debian\.tar\.xz$') ||
  die "$dsc names no debian.tar.xz"

# Extract into a scratch tree and move it in place only when it is complete.
tree="$dest/openfoam"
scratch="$dest/openfoam.tmp"
rm -rf "$tree" "$scratch"
mkdir -p "$scratch"
say "extracting src/ wmake/ META-INFO/ applications/solvers/ of $orig"
tar -xjf "$download/$orig" -C "$scratch" --no-same-owner --strip-components=1 --wildcards --no-wildcards-match-slash \
    '*/src' '*/wmake' '*/META-INFO' '*/applications/solvers' || die "extracting $orig failed"
[ -f "$scratch/src/OpenFOAM/Make/files" ] || die "$orig has no src/OpenFOAM: not an OpenFOAM tarball"

api=$(sed -n 's/^api=//p' "$scratch/META-INFO/api-info")
patch_level=$(sed -n 's/^patch=//p' "$scratch/META-INFO/api-info")
[ "$api.$patch_level" = "$upstream_version" ] ||
  die "$orig contains OpenFOAM api=$api patch=$patch_level, expected $upstream_version"

# Debian's patches: apply them, but only if they stay inside what was extracted (the
# headers must be those the libraries were compiled from).
mkdir -p "$scratch/debian-patches"
series="$scratch/debian-patches/debian/patches/series"
if tar -tJf "$download/$debian_tar" | grep -q '^debian/patches/series$'; then
  tar -xJf "$download/$debian_tar" --no-same-owner -C "$scratch/debian-patches" debian/patches ||
    die "extracting debian/patches of $debian_tar failed"
  for p in $(grep -v '^[[:blank:]]*#' "$series"); do
    for f in $(sed -n 's|^+++ [^/]*/\([^ \t]*\).*|\1|p' "$scratch/debian-patches/debian/patches/$p"); do
      [ -e "$scratch/$f" ] || die "Debian patch $p changes $f, which this script does not extract"
    done
    (cd "$scratch" && patch -p1 --quiet --forward < "debian-patches/debian/patches/$p") ||
      die "Debian patch $p does not apply"
  done
fi
rm -rf "$scratch/debian-patches"

# wmakeLnInclude: every source of the folder (recursively, skipping lnInclude, Make, config
# and noLink) gets a relative symlink in <folder>/lnInclude.
ln_include() {
  [ -d "$1" ] || die "lnInclude folder $1 does not exist"
  [ -d "$1/lnInclude" ] && return 0
  mkdir "$1/lnInclude"
  count=$((count + 1))
  (cd "$1/lnInclude" &&
   find .. \( -name lnInclude -o -name Make -o -name config -o -name noLink \) -prune -o \
     \( -name '*.[CHch]' -o -name '*.cc' -o -name '*.hh' -o -name '*.[ch]xx' -o -name '*.[ch]pp' \
        -o -name '*.type' \) -print |
   LC_ALL=C sort | awk -F/ '!seen[$NF]++' | xargs -r ln -s -t .) ||
    die "linking $1/lnInclude failed"
}
say "building lnInclude folders"
count=0
# Folders built as libraries (wmake makes their lnInclude) ...
for files in $(cd "$scratch" && find src applications/solvers -path '*/Make/files' -type f | LC_ALL=C sort); do
  if grep -q '^[[:blank:]]*LIB[[:blank:]]*=' "$scratch/$files"; then
    ln_include "$scratch/${files%/Make/files}"
  fi
done
# ... and the header-only folders that an Allwmake links by hand.
for allwmake in $(cd "$scratch" && find src applications/solvers -name 'Allwmake*' -type f | LC_ALL=C sort); do
  for folder in $(sed -n 's/^[[:blank:]]*wmakeLnInclude[[:blank:]]\+\(-u[[:blank:]]\+\)\{0,1\}\([^ \t;]*\).*/\2/p' \
                  "$scratch/$allwmake" | sed 's/"//g; s/\${WM_OSTYPE:-POSIX}/POSIX/'); do
    ln_include "$scratch/${allwmake%/*}/$folder"
  done
done
for header in OpenFOAM/lnInclude/argList.H OSspecific/POSIX/lnInclude/POSIX.H \
              finiteVolume/lnInclude/fvCFD.H TurbulenceModels/phaseIncompressible/lnInclude/PhaseIncompressibleTurbulenceModel.H; do
  [ -e "$scratch/src/$header" ] || die "lnInclude folders incomplete: no src/$header"
done

mv "$scratch" "$tree"
echo "$stamp_text" > "$stamp"
say "prepared OpenFOAM $upstream_version (api $api) in $tree: $count lnInclude folders"
