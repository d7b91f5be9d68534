#!/usr/bin/env python3
"""The committed figures folder: 15 SVGs, each a parsed <svg> document of more than 50
elements, and 15 PNGs, each starting with the PNG signature (the PNGs are for the README
and are not byte-compared).  Usage: figures_well_formed.py FIGURES_DIR"""
import glob
import sys
import xml.etree.ElementTree as ElementTree

PNG_SIGNATURE = bytes([137, 80, 78, 71, 13, 10, 26, 10])


def svg_is_well_formed(path):
    root = ElementTree.parse(path).getroot()
    return root.tag.endswith("svg") and len(list(root.iter())) > 50


def png_is_well_formed(path):
    with open(path, "rb") as png:
        return png.read(8) == PNG_SIGNATURE


def main(folder):
    svgs = sorted(glob.glob(folder + "/*.svg"))
    pngs = sorted(glob.glob(folder + "/*.png"))
    ok = (len(svgs) == len(pngs) == 15 and all(svg_is_well_formed(s) for s in svgs)
          and all(png_is_well_formed(p) for p in pngs))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
