#!/usr/bin/python3
"""Contact sheets of the layout: every preset at one classroom size and font scale, tiled
into one PNG, for people to look at (issue 22: rows cut, panels over the subject, labels
on one another). `make contact-sheet` writes build/contact-sheets/SIZE-xSCALE.png.

usage: tools/contact_sheet.py GIMBAL_LAB OUT_DIR
"""
import os
import subprocess
import sys
import tempfile

from PIL import Image

# The sizes of the layout issue: projectors, a laptop, a screen, a phone held upright (its
# 390×844 CSS pixels at two device pixels each, so font scale 2), with font scales.
SHEETS = [((1024, 768), 1.0), ((1280, 720), 1.0), ((1366, 768), 1.0), ((1920, 1080), 1.0),
          ((1280, 720), 2.0), ((1920, 1080), 2.0), ((780, 1688), 2.0)]
COLUMNS = 4
TILE_WIDTH = 640  # each frame scaled to this width


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__.strip().splitlines()[-1])
    exe, out_dir = sys.argv[1], sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    presets = subprocess.run([exe, "snapshot", "--list-presets"], check=True,
                             capture_output=True, text=True).stdout.split()
    with tempfile.TemporaryDirectory() as tmp:
        for (width, height), scale in SHEETS:
            tiles = []
            for preset in presets:
                path = os.path.join(tmp, f"{preset}.png")
                subprocess.run([exe, "snapshot", "--preset", preset, "--width", str(width),
                                "--height", str(height), "--scale", str(scale), "-o", path],
                               check=True, capture_output=True)
                image = Image.open(path).convert("RGB")
                tiles.append(image.resize((TILE_WIDTH, round(height * TILE_WIDTH / width))))
            rows = (len(tiles) + COLUMNS - 1) // COLUMNS
            tile_height = tiles[0].height
            sheet = Image.new("RGB", (COLUMNS * TILE_WIDTH, rows * tile_height), "black")
            for k, tile in enumerate(tiles):
                sheet.paste(tile, ((k % COLUMNS) * TILE_WIDTH, (k // COLUMNS) * tile_height))
            name = os.path.join(out_dir, f"{width}x{height}-x{scale:g}.png")
            sheet.save(name)
            print(f"wrote {name} ({len(tiles)} presets)")


if __name__ == "__main__":
    main()
