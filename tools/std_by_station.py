#!/usr/bin/env python3
"""PDEM against Monte Carlo, station by station: the std error of every density method at every
station of `comparison_<response>.csv` (written by `stochrail study --method mc --compare PDEM`),
set against the Monte Carlo std's own standard error.

The standard error of a sample std s from N samples of a response with kurtosis k is
s·sqrt((k − 1)/(4N)) to first order; k is computed per station from the Monte Carlo samples
(`samples/*.bin`, little-endian f64, one response after another, each `rows` values
`pitch_m` apart from `first_mileage_m`). The z value of a station is (std_PDEM − std_MC) / se. No station is averaged
or normalised by the largest value: the table gives the worst station, how many exceed 5 %, and
the worst |z|.

    python3 tools/std_by_station.py MC_DIR [--pdem PDEM_DIR] [--from 2] [--to 38]

With --pdem, also the 90 % band p95 − p05 per station: of the study's density (`stats_<r>.csv`),
of the weighted points (`spread_<r>.csv`) and of the Monte Carlo samples.

Needs numpy. Not used by the tests.
"""

import argparse
import csv
import glob
import json
import os

import numpy as np


def load_mc(mc_dir):
    """The Monte Carlo samples: (responses, first mileage, pitch, array samples × responses × rows)."""
    records = []
    meta = None
    for j in sorted(glob.glob(os.path.join(mc_dir, "samples", "sample_*.json"))):
        m = json.load(open(j))
        if not m.get("completed"):
            continue
        b = np.fromfile(j[:-5] + ".bin", dtype="<f8")
        records.append(b.reshape(len(m["responses"]), m["rows"]))
        meta = m
    if meta is None:
        raise SystemExit(f"{mc_dir}: no finished Monte Carlo sample")
    return meta["responses"], meta["first_mileage_m"], meta["pitch_m"], np.stack(records)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mc_dir")
    ap.add_argument("--from", dest="lo", type=float, default=2.0)
    ap.add_argument("--to", dest="hi", type=float, default=None)
    ap.add_argument("--limit", type=float, default=0.05)
    ap.add_argument("--pdem", default=None)
    args = ap.parse_args()
    names, first, pitch, x = load_mc(args.mc_dir)
    n = x.shape[0]
    print(f"{n} Monte Carlo samples, {x.shape[2]} rows of {pitch} m from {first} m")
    print(
        "| response | method | stations | worst std error (at m) | stations > 5 % | mean |error| "
        "| worst |z| | median MC se |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for r, name in enumerate(names):
        path = os.path.join(args.mc_dir, f"comparison_{name}.csv")
        if os.path.exists(path):
            rows = list(csv.DictReader(open(path)))
        elif args.pdem and os.path.exists(os.path.join(args.pdem, f"stats_{name}.csv")):
            # A Monte Carlo run still going (or stopped): the study's own density from its stats.
            rows = [
                {"mileage_m": a["mileage_m"], "std_density": a["std"], "std_points": a["point_std"]}
                for a in csv.DictReader(open(os.path.join(args.pdem, f"stats_{name}.csv")))
            ]
        else:
            continue
        t = np.array([float(row["mileage_m"]) for row in rows])
        hi = args.hi if args.hi is not None else t[-1] - args.lo
        keep = (t >= args.lo - 1e-9) & (t <= hi + 1e-9)
        idx = np.rint((t[keep] - first) / pitch).astype(int)
        v = x[:, r, idx]
        std_mc = v.std(axis=0, ddof=1)
        c = v - v.mean(axis=0)
        m2 = (c**2).mean(axis=0)
        m4 = (c**4).mean(axis=0)
        with np.errstate(invalid="ignore", divide="ignore"):
            kurt = np.where(m2 > 0, m4 / m2**2, 3.0)
        se = std_mc * np.sqrt(np.maximum(kurt - 1.0, 0.0) / (4.0 * n))
        methods = [k[4:] for k in rows[0] if k.startswith("std_") and k != "std_mc"]
        for method in methods:
            std = np.array([float(row[f"std_{method}"]) for row in rows])[keep]
            ok = std_mc > 0
            err = np.where(ok, std / np.where(ok, std_mc, 1.0) - 1.0, 0.0)
            z = np.where(se > 0, (std - std_mc) / np.where(se > 0, se, 1.0), 0.0)
            w = int(np.argmax(np.abs(err)))
            print(
                f"| {name} | {method} | {ok.sum()} | {100 * err[w]:+.2f} % ({t[keep][w]:.2f}) "
                f"| {(np.abs(err) > args.limit).sum()} | {100 * np.abs(err).mean():.2f} % "
                f"| {np.abs(z).max():.1f} | {100 * np.median(se[ok] / std_mc[ok]):.2f} % |"
            )


    if args.pdem:
        band_table(args, names, first, pitch, x)


def band_table(args, names, first, pitch, x):
    print()
    print("| response | stations | density band / MC band − 1: median, worst (at m), > 10 % "
          "| points band / MC band − 1: median, worst (at m), > 10 % |")
    print("|---|---|---|---|")
    for r, name in enumerate(names):
        sp = os.path.join(args.pdem, f"spread_{name}.csv")
        st = os.path.join(args.pdem, f"stats_{name}.csv")
        if not (os.path.exists(sp) and os.path.exists(st)):
            continue
        spread = list(csv.DictReader(open(sp)))
        stats = list(csv.DictReader(open(st)))
        t = np.array([float(a["mileage_m"]) for a in stats])
        hi = args.hi if args.hi is not None else t[-1] - args.lo
        keep = (t >= args.lo - 1e-9) & (t <= hi + 1e-9)
        dens = np.array([float(a["p95"]) - float(a["p05"]) for a in stats])[keep]
        pts = np.array([float(a["point_spread_p95_p05"]) for a in spread])[keep]
        idx = np.rint((t[keep] - first) / pitch).astype(int)
        q = np.quantile(x[:, r, idx], [0.05, 0.95], axis=0)
        mc = q[1] - q[0]
        ok = mc > 0
        cols = []
        for est in (dens, pts):
            e = est[ok] / mc[ok] - 1.0
            w = int(np.argmax(np.abs(e)))
            cols.append(
                f"{100 * np.median(e):+.1f} %, {100 * e[w]:+.1f} % ({t[keep][ok][w]:.2f}), "
                f"{(np.abs(e) > 0.10).sum()}"
            )
        print(f"| {name} | {ok.sum()} | {cols[0]} | {cols[1]} |")


if __name__ == "__main__":
    main()
