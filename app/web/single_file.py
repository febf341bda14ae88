#!/usr/bin/python3
"""The one-file page, for a disk, a USB stick or a download, where a page may fetch nothing
beside it: the site's index.html with its program (gimbal-lab.js) inside, and its
WebAssembly and font gzip'd in base64, which the page's loader unpacks with the browser's
DecompressionStream and hands to the program (Module.wasmBinary, Module.getPreloadedPackage).
The site's preload links are left out.

    single_file.py SITE_DIR OUT.html
"""
import base64
import gzip
import pathlib
import sys

BEGIN, END = "<!-- preload: begin", "<!-- preload: end -->\n"


def packed(path):
    return base64.b64encode(gzip.compress(path.read_bytes(), 9, mtime=0)).decode("ascii")


def main(site, out):
    html = (site / "index.html").read_text(encoding="utf-8")
    program = (site / "gimbal-lab.js").read_text(encoding="utf-8")
    if "</script" in program:
        sys.exit("single_file.py: gimbal-lab.js holds </script, which would end its element")
    if BEGIN not in html or END not in html or "<body>\n" not in html:
        sys.exit("single_file.py: index.html has not the markers this script looks for")
    html = html[:html.index(BEGIN)] + html[html.index(END) + len(END):]
    # First in the body: the loader, further down, looks for them.
    inside = (f'<script type="text/plain" id="program">{program}</script>\n'
              f'<script type="text/plain" id="wasm">{packed(site / "gimbal-lab.wasm")}</script>\n'
              f'<script type="text/plain" id="data">{packed(site / "gimbal-lab.data")}</script>\n')
    html = html.replace("<body>\n", "<body>\n" + inside, 1)
    # Written beside and renamed, so an interrupted build never leaves half a page.
    temporary = out.with_name(out.name + ".tmp")
    temporary.write_text(html, encoding="utf-8")
    temporary.replace(out)


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]))
