#!/bin/sh
# Fetches the sources of the GIF encoder's libraries for the browser build into DIR (make
# web): giflib 5.2.1 and libimagequant 2.17.0, the versions Debian 12's libgif-dev and
# libimagequant-dev are built from, with Debian's patches applied. Debian ships them for
# x86-64 only; Emscripten compiles these C sources as the page's own (cmake/Web.cmake). A
# build dependency, like the Debian packages: fetched, never committed. Uses the deb-src line
# fetch_imgui_source.sh adds (run it first).
#   app/web/fetch_encoder_sources.sh DIR
set -eu
dir=$1
mkdir -p "$dir/encoder-download"
cd "$dir/encoder-download"
for source in giflib=5.2.1-2.5+deb12u1:giflib-5.2.1:egif_lib.c \
              libimagequant=2.17.0-1:libimagequant-2.17.0:libimagequant.c; do
  package=${source%%:*}
  rest=${source#*:}
  folder=${rest%%:*}
  check=${rest#*:}
  if [ -f "../$folder/$check" ]; then continue; fi
  if ! apt-get source --download-only "$package" >/dev/null 2>&1; then
    echo "make web: could not fetch Debian's $package source package (deb-src: docs/web.md)"
    exit 1
  fi
  # Extracted with Debian's patches, as the binary package was built.
  dpkg-source --no-check -x "${package%%=*}_$(echo "${package#*=}" | sed 's/^[0-9]*://').dsc" \
    "../$folder" >/dev/null
  test -f "../$folder/$check"
done
