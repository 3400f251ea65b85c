"""Build data/stars.npz from d3-celestial's data/stars.14.json (XHIP-based, 118k stars to V ≈ 14).

d3-celestial is Copyright (c) 2015, Olaf Frohn, BSD 3-clause licence (data/LICENSE.d3-celestial).
Each GeoJSON feature holds the Hipparcos number (id), V magnitude (mag), B−V (bv, "" if unknown)
and [RA, Dec] in degrees (RA in −180…180). Written: J2000 unit vectors (float32), V, B−V,
T_eff and m_bol from relviz.sky.catalog's published formulas, sorted by V (then HIP).

Rebuild:  python data/build_stars.py                 (runs `npm pack d3-celestial@0.7.35`)
          python data/build_stars.py --json PATH     (an already unpacked stars.14.json)
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from relviz.sky.catalog import (DEFAULT_BV, STAR_FILE_VERSION, bolometric_correction_v,  # noqa: E402
                            effective_temperature_from_bv)

PACKAGE = "d3-celestial@0.7.35"
MEMBER = "package/data/stars.14.json"


def fetch_json(workdir: Path) -> Path:
    """`npm pack` the package into workdir and extract stars.14.json."""
    subprocess.run(["npm", "pack", PACKAGE], cwd=workdir, check=True, capture_output=True)
    (tarball,) = workdir.glob("d3-celestial-*.tgz")
    with tarfile.open(tarball) as archive:
        archive.extract(MEMBER, workdir, filter="data")
    return workdir / MEMBER


def build(stars_json: Path) -> dict[str, np.ndarray]:
    features = json.loads(stars_json.read_text())["features"]
    hip = np.array([f["id"] for f in features], dtype=np.int32)
    vmag = np.array([f["properties"]["mag"] for f in features], dtype=np.float64)
    bv_text = [f["properties"]["bv"].strip() for f in features]
    has_bv = np.array([text != "" for text in bv_text])
    bv = np.array([float(text) if text else DEFAULT_BV for text in bv_text])
    ra, dec = np.radians(np.array([f["geometry"]["coordinates"] for f in features], dtype=np.float64)).T
    directions = np.stack([np.cos(dec) * np.cos(ra), np.cos(dec) * np.sin(ra), np.sin(dec)], axis=-1)
    temperature = effective_temperature_from_bv(bv)
    mbol = vmag + bolometric_correction_v(temperature)
    order = np.lexsort((hip, vmag))
    return {
        "directions": directions[order].astype(np.float32),
        "vmag": vmag[order].astype(np.float32),
        "bv": bv[order].astype(np.float32),
        "has_bv": has_bv[order],
        "temperature": temperature[order].astype(np.float32),
        "mbol": mbol[order].astype(np.float32),
        "hip": hip[order],
        "version": np.array(STAR_FILE_VERSION),
        "source": np.array(f"{PACKAGE} {MEMBER} (XHIP-based), BSD-3-Clause, (c) 2015 Olaf Frohn"),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", type=Path, help="path of stars.14.json (default: npm pack it)")
    args = parser.parse_args()
    out = Path(__file__).resolve().parent / "stars.npz"
    with tempfile.TemporaryDirectory() as workdir:
        stars_json = args.json or fetch_json(Path(workdir))
        table = build(stars_json)
    np.savez_compressed(out, **table)
    print(f"wrote {out} ({out.stat().st_size} bytes): {table['vmag'].size} stars, "
          f"{(~table['has_bv']).sum()} without B−V, V {table['vmag'][0]:.2f} … {table['vmag'][-1]:.2f}")


if __name__ == "__main__":
    main()
