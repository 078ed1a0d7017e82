#!/usr/bin/env python3
"""Write a swellcheck sample directory as a LAMMPS data file (2D bonded disks).

Usage: write_lammps_data.py [--sample DIR] [--out FILE] [options]

Reads DIR/particles.csv (id,x,y,D), DIR/bonds.csv (i,j,arm_i_x,...) and
DIR/sample.json (R0, centre) -- by default the embedded paper sample,
pipeline/samples/paper/ -- and writes a data file for

    atom_style hybrid sphere bond

whose Atoms lines are "atom-ID atom-type x y z diameter density molecule-ID"
(LAMMPS ids are swellcheck ids + 1; one atom type; z = 0; molecule 0).

Mass. swellcheck's disks have the 2D mass m = rho pi D^2/4 (rho: mass per
unit area, Sample/density). LAMMPS's sphere style turns the per-atom density
column into the mass of a 3D ball, m = density (4/3) pi (D/2)^3, in 2D as in
3D (checked on the Debian build, LAMMPS 29 Sep 2021: read_data multiplies by
the ball volume whatever the dimension). The density column is therefore
written per atom as rho_3d = rho pi D^2/4 / ((4/3) pi (D/2)^3) = 3 rho / (2 D),
which gives every atom exactly swellcheck's 2D mass (to the 17 significant
digits printed). The moment of inertia m D^2/8 of a disk is matched by the
deck's `fix nve/sphere disc` (LAMMPS's default is the ball's 0.4 m r^2).

Bonds. bond_style harmonic needs a rest length r0 per bond type. The default
(--bond-types per-bond) gives every bond its own type with r0 = the bond's
current centre distance, so the network starts force-free as swellcheck's
does (swellcheck's bonds are at rest in the prepared sample). LAMMPS stores
and looks up one (K, r0) pair per type, so 2116 types cost the same per step
as one (measured: see README.md). --bond-types single writes one type with
r0 = the mean centre distance instead: the network then starts prestressed
and moves, which is a different (not force-free) state; it is only there to
show that the type count does not matter for speed.

The harmonic bond's energy is K (r - r0)^2, its force 2 K (r - r0); K =
E_n / 2 (--normal-stiffness E_n, default the paper-swelling scene's 1) gives
swellcheck's normal bond force E_n d_n.

The box is the sample's bounding box widened by --margin (default 0.5) times
R0 on each side in x and y; z spans [-0.5, 0.5] (periodic in 2D).

Printed on stdout: "key value" lines (atoms, bonds, bond_types, dmin, dmax,
meff, pair counts): the pair counts are the pairs within (D_i + D_j)/2 +
--skin (what LAMMPS's granular neighbour list holds) and those that overlap,
each with how many are bonded pairs. meff is the mean, over the bonds, of the pair's effective mass
m_i m_j / (m_i + m_j), which the deck uses to turn swellcheck's damping ratio
into gran/hooke/history's gamma_n.
"""

import argparse
import csv
import json
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SAMPLE = os.path.normpath(os.path.join(HERE, "..", "..", "..", "pipeline", "samples", "paper"))


def read_particles(path):
    particles = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            particles.append((int(row["id"]), float(row["x"]), float(row["y"]), float(row["D"])))
    particles.sort()
    for k, p in enumerate(particles):
        if p[0] != k:
            raise SystemExit(f"{path}: ids are not 0..N-1 (found {p[0]} at position {k})")
    return particles


def read_bonds(path, n):
    bonds = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            i, j = int(row["i"]), int(row["j"])
            if not (0 <= i < n and 0 <= j < n) or i == j:
                raise SystemExit(f"{path}: bond ({i}, {j}) names no pair of the {n} particles")
            bonds.append((i, j))
    return bonds


def pairs_within(particles, skin):
    """Pairs closer than (D_i + D_j)/2 + skin: what a granular neighbour list
    with this skin holds right after a build (a cell grid, not all pairs)."""
    size = max(p[3] for p in particles) + skin
    cells = {}
    for k, (_, x, y, _) in enumerate(particles):
        cells.setdefault((math.floor(x / size), math.floor(y / size)), []).append(k)
    pairs = []
    for (cx, cy), members in cells.items():
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in cells.get((cx + dx, cy + dy), ()):
                    for i in members:
                        if i < j:
                            pi, pj = particles[i], particles[j]
                            if math.hypot(pj[1] - pi[1], pj[2] - pi[2]) < (pi[3] + pj[3]) / 2 + skin:
                                pairs.append((i, j))
    return pairs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--sample", default=DEFAULT_SAMPLE, help="sample directory (default: the embedded paper sample)")
    ap.add_argument("--out", default="bonded_disks.data", help="data file to write (default: bonded_disks.data)")
    ap.add_argument("--density", type=float, default=1.0, help="swellcheck's 2D density rho, mass per unit area (default 1)")
    ap.add_argument("--normal-stiffness", type=float, default=1.0, help="E_n; the bonds' K = E_n/2 (default 1)")
    ap.add_argument("--bond-types", choices=["per-bond", "single"], default="per-bond",
                    help="per-bond: one type per bond, r0 = its centre distance (force-free start; default); "
                         "single: one type, r0 = the mean centre distance")
    ap.add_argument("--skin", type=float, default=0.1,
                    help="neighbour skin for the printed pair counts (default 0.1: the scene's 0.1 D_min)")
    ap.add_argument("--margin", type=float, default=0.5, help="box margin on each side, in R0 (default 0.5)")
    args = ap.parse_args(argv)

    particles = read_particles(os.path.join(args.sample, "particles.csv"))
    bonds = read_bonds(os.path.join(args.sample, "bonds.csv"), len(particles))
    with open(os.path.join(args.sample, "sample.json")) as f:
        meta = json.load(f)
    r0_sample = float(meta["R0"])

    rho = args.density
    mass = [rho * math.pi * d * d / 4.0 for (_, _, _, d) in particles]
    lengths = [math.hypot(particles[j][1] - particles[i][1], particles[j][2] - particles[i][2]) for i, j in bonds]

    xs = [p[1] for p in particles]
    ys = [p[2] for p in particles]
    dmax = max(p[3] for p in particles)
    dmin = min(p[3] for p in particles)
    pad = args.margin * r0_sample + dmax
    xlo, xhi = min(xs) - pad, max(xs) + pad
    ylo, yhi = min(ys) - pad, max(ys) + pad

    k_bond = args.normal_stiffness / 2.0
    if args.bond_types == "per-bond":
        coeffs = lengths
        types = list(range(1, len(bonds) + 1))
    else:
        coeffs = [sum(lengths) / len(lengths)]
        types = [1] * len(bonds)

    with open(args.out, "w") as f:
        f.write(f"swellcheck sample {os.path.abspath(args.sample)} as 2D bonded disks "
                f"(atom_style hybrid sphere bond; mass rho pi D^2/4 with rho = {rho!r}; "
                f"bond types {args.bond_types})\n\n")
        f.write(f"{len(particles)} atoms\n{len(bonds)} bonds\n1 atom types\n{len(coeffs)} bond types\n\n")
        f.write(f"{xlo!r} {xhi!r} xlo xhi\n{ylo!r} {yhi!r} ylo yhi\n-0.5 0.5 zlo zhi\n\n")
        # hybrid sphere+bond wants per-type masses too; LAMMPS uses the per-atom
        # ones. Section comments name styles (LAMMPS checks them): no prose there.
        # Atoms: id type x y z diameter density molecule; Bond Coeffs: type K r0.
        f.write("Masses\n\n1 1.0\n\n")
        f.write("Bond Coeffs # harmonic\n\n")
        for t, r0 in enumerate(coeffs, start=1):
            f.write(f"{t} {k_bond!r} {r0!r}\n")
        f.write("\nAtoms # hybrid\n\n")
        for (pid, x, y, d) in particles:
            rho3 = 3.0 * rho / (2.0 * d)  # ball of diameter d at rho3 weighs rho pi d^2 / 4
            f.write(f"{pid + 1} 1 {x!r} {y!r} 0.0 {d!r} {rho3!r} 0\n")
        f.write("\nBonds\n\n")
        for b, ((i, j), t) in enumerate(zip(bonds, types), start=1):
            f.write(f"{b} {t} {i + 1} {j + 1}\n")

    meff = sum(mass[i] * mass[j] / (mass[i] + mass[j]) for i, j in bonds) / len(bonds)
    out = sys.stdout
    out.write(f"data {os.path.abspath(args.out)}\n")
    out.write(f"atoms {len(particles)}\nbonds {len(bonds)}\nbond_types {len(coeffs)}\n")
    out.write(f"dmin {dmin!r}\ndmax {dmax!r}\nmeff {meff!r}\n")
    near = pairs_within(particles, args.skin)
    bonded = {(min(i, j), max(i, j)) for i, j in bonds}
    touching = [(i, j) for i, j in near
                if math.hypot(particles[j][1] - particles[i][1], particles[j][2] - particles[i][2])
                < (particles[i][3] + particles[j][3]) / 2]
    out.write(f"pairs_within_skin {len(near)}\nbonded_pairs_within_skin {sum(p in bonded for p in near)}\n")
    out.write(f"overlapping_pairs {len(touching)}\nbonded_overlapping_pairs {sum(p in bonded for p in touching)}\n")
    out.write(f"bond_length_min {min(lengths)!r}\nbond_length_max {max(lengths)!r}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
