#!/bin/sh
# Fetches Dear ImGui 1.86's sources for the browser build into DIR/imgui-1.86 (make web).
# libimgui-dev ships only headers, an x86-64 archive and the backends; the core sources are
# in Debian's source package, which needs a deb-src line (docs/web.md). They are a build
# dependency, like the Debian packages: fetched, never committed.
#   app/web/fetch_imgui_source.sh DIR
set -eu
dir=$1
version=1.86+ds
if [ -f "$dir/imgui-1.86/imgui.cpp" ]; then exit 0; fi
mkdir -p "$dir/imgui-download"
cd "$dir/imgui-download"
if ! apt-get source --download-only "imgui=$version-1" >/dev/null 2>&1; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "make web: Debian's imgui source package is needed; as root, add a deb-src line"
    echo "  (docs/web.md) and run: apt-get update; or run make web as root"
    exit 1
  fi
  echo "make web: adding Debian's deb-src line for the imgui source package"
  printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: bookworm\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
    > /etc/apt/sources.list.d/gimbal-lab-deb-src.sources
  # A full update (not only the new list), so the binary package lists stay current too.
  apt-get update >/dev/null
  apt-get source --download-only "imgui=$version-1"
fi
tar xf "imgui_$version.orig.tar.xz" -C ..
test -f ../imgui-1.86/imgui.cpp
