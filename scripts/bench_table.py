#!/usr/bin/env python3
"""Prints the speed table from bench/speed's JSON output (scripts/bench.sh runs both).

Benchmarks are named <op>/<library>/<scalar>/<N>. For every name the fastest repetition counts
(real time: the multi-threaded runs' CPU time counts one thread only). Printed, as Markdown:
  1. scalar ops: orient's loop vs Eigen's and glm's, ns per element and ratios (< 1: orient faster);
  2. batch kernels: the faster of orient_batch and orient_soa, ns and cycles per element (clock
     from the dependent-add chain clock_add_chain/cpu/int64/100000); for float also the cycles
     per element at N = 256 (every kernel's arrays fit the 32 KB L1 data cache: the compute
     limit, which N = 65536 (3 MB of arrays, beyond a 1 MB L2) mixes with L3 bandwidth and
     N = 2048 with L2's; the kernels are branch-free, so the small N does not flatter them as it
     does branchy scalar code; the call's fixed cost, some tens of cycles, is included), the
     cycles per element from N = 64 to 256 ((t(256) − t(64))/192: the same in-L1 throughput
     without that fixed cost, which is mostly the latency of the call's last vector iteration,
     a constant), the compute-limit goal (judged on the latter),
     speed-up over orient's scalar loop and of two threads over one, and at N = 4,000,000 the
     fraction of the measured STREAM bandwidth (the larger of copy and triad, same scalar, with
     ordinary stores: the goal's reference) and of the same with non-temporal stores
     (stream_*_nt, the ceiling of kernels that stream their output);
  3. the reference measurements (clock, STREAM);
  4. the goals of issue 5, each with the measured values it is judged on and "met" or "not met":
     every scalar op at most the faster peer's time; quaternion → Euler ≥ 3× Eigen's
     eulerAngles; the float batch compute limits (above); the memory-bound batch kernels at
     N = 4,000,000 ≥ 80 % of STREAM; two threads ≥ 1.8× one for the compute-bound kernels.
Rows are in the order of ORDER below (the issue's list), then alphabetical.
With a second JSON file (scripts/bench.sh on an AVX-512 machine: the float batch kernels at
N = 64 and 256 and the clock, from a build for x86-64-v3, i.e. AVX2 and FMA), the batch table also
prints those kernels' cycles per element from N = 64 to 256 in that build, and the compute-limit
goals, which issue 5 states for AVX2, are judged on them (on the first file's otherwise).
With --o2 FILE (scripts/bench.sh: the batch kernels at N = 65536 from a build at -O2, CMake's
RelWithDebInfo, with the first build's -march), a last table prints each batch kernel's time per
element at -O2 beside the first file's (-O3, CMake's Release) and their ratio: how fast the batch
calls run for users whose builds take -O2.
Usage: bench_table.py speed.json [speed-avx2.json] [--o2 speed-o2.json]
"""
import json
import sys
from collections import defaultdict

# Compute limits per element, float, AVX2, in cycles (issue 5); the goal is within 1.5x of them.
# Array length of the compute-limit measurement (float batch kernels, arrays in L1).
SMALL_N = 256
# The shorter array of the marginal (fixed-cost-free) cycles per element, t(SMALL_N) − t(TINY_N).
TINY_N = 64

CYCLE_GOALS = {
    "quat_product": 1.0,
    "rotate_vec3": 1.1,
    "quat_to_mat3": 1.3,
    "nlerp": 1.0,
    "slerp_fast": 4.0,
    "quat_to_euler_zyx": 7.0,
    "quat_to_euler_zxz": 7.0,
}
UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
# The batch kernels bound by memory at N = 4,000,000 (a few cycles per element; goal: >= 80 % of
# STREAM there) and the compute-bound ones judged on two threads (goal: >= 1.8x one thread).
MEMORY_BOUND = ("quat_product", "rotate_vec3", "rotate_vec3_by_one", "quat_to_mat3",
                "mat3_to_quat", "normalize", "nlerp", "slerp_fast")
STREAM_GOAL = 80.0
THREADED = ("slerp", "quat_to_euler_zyx", "quat_to_euler_zxz")
THREADS_GOAL = 1.8
EULER_GOAL = 3.0
# Row order: the list of ops, then the rest alphabetically.
ORDER = ("quat_product", "rotate_vec3", "rotate_vec3_by_one", "quat_to_mat3", "mat3_to_quat",
         "normalize", "slerp", "nlerp", "slerp_fast", "axis_angle_to_quat", "quat_to_axis_angle",
         "euler_zyx_to_quat", "quat_to_euler_zyx", "euler_zxz_to_quat", "quat_to_euler_zxz",
         "mat3_to_euler_zyx", "mat3_to_euler_zxz", "track_linear", "track_cubic_spline",
         "track_squad")


def load(path):
    with open(path) as f:
        data = json.load(f)
    best = {}  # name -> (real ns per iteration, bytes per iteration)
    for b in data["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration" or "error_occurred" in b:
            continue
        name = b.get("run_name", b["name"])
        real = b["real_time"] * UNIT_NS[b.get("time_unit", "ns")]
        cpu = b["cpu_time"] * UNIT_NS[b.get("time_unit", "ns")]
        # bytes_per_second is a rate over CPU time: bytes per iteration = rate * cpu time.
        nbytes = b.get("bytes_per_second", 0.0) * cpu * 1e-9
        if name not in best or real < best[name][0]:
            best[name] = (real, nbytes)
    return data.get("context", {}), best


def per_element(best):
    """(op, library, scalar, n) -> (ns per element, bytes per second real), and the clock in GHz
    (None without the clock benchmark)."""
    per = {}
    for name, (real, nbytes) in best.items():
        parts = name.split("/")
        if len(parts) != 4:
            continue
        op, lib, scalar, n = parts
        n = int(n)
        per[(op, lib, scalar, n)] = (real / n, nbytes / (real * 1e-9) if real > 0 else 0.0)
    ghz = None
    if ("clock_add_chain", "cpu", "int64", 100000) in per:
        ghz = 1.0 / per[("clock_add_chain", "cpu", "int64", 100000)][0]
    return per, ghz


def marginal_cycles(per, ghz, op, scalar):
    """(t(SMALL_N) − t(TINY_N)) / (SMALL_N − TINY_N) in cycles, of the faster layout, or None."""
    marginal = []
    for l in ("orient_batch", "orient_soa"):
        s_ns, t_ns = per.get((op, l, scalar, SMALL_N)), per.get((op, l, scalar, TINY_N))
        if s_ns is not None and t_ns is not None and ghz:
            marginal.append((s_ns[0] * SMALL_N - t_ns[0] * TINY_N) / (SMALL_N - TINY_N) * ghz)
    return min(marginal) if marginal else None


def main(path, avx2_path=None, o2_path=None):
    context, best = load(path)
    per, ghz = per_element(best)
    avx2, avx2_ghz = per_element(load(avx2_path)[1]) if avx2_path else ({}, None)
    stream, stream_nt = {}, {}
    for scalar in ("float", "double"):
        for ref, nt in ((stream, False), (stream_nt, True)):
            bw = [per[k][1] for k in per if k[0].startswith("stream_") and k[2] == scalar
                  and k[3] == 4000000 and k[0].endswith("_nt") == nt]
            if bw:
                ref[scalar] = max(bw)

    ops = []
    for k in per:
        if k[1] in ("cpu", "stream"):
            continue
        if (k[0], k[2], k[3]) not in ops:
            ops.append((k[0], k[2], k[3]))
    ops.sort(key=lambda k: (ORDER.index(k[0]) if k[0] in ORDER else len(ORDER), k[0],
                            k[1] != "float", k[2]))
    goals = []  # (kind, goal, measured text, met); kinds printed in this order

    def ns(op, lib, scalar, n):
        v = per.get((op, lib, scalar, n))
        return v[0] if v else None

    def fmt(x, digits=2):
        return "–" if x is None else f"{x:.{digits}f}"

    print(f"Machine: {context.get('host_name', '?')}, {context.get('num_cpus', '?')} CPUs, "
          f"clock {fmt(ghz)} GHz (dependent-add chain); STREAM at 4,000,000 elements: "
          + ", ".join(f"{s} {stream[s] / 1e9:.1f} GB/s" for s in stream)
          + ("; with non-temporal stores: "
             + ", ".join(f"{s} {stream_nt[s] / 1e9:.1f} GB/s" for s in stream_nt) if stream_nt else "")
          + f"; load average at start {context.get('load_avg', '?')}"
          + (f"; x86-64-v3 (AVX2) build: clock {fmt(avx2_ghz)} GHz" if avx2_path else ""))
    print()
    print("Scalar operations (a loop calling each library's function; ratio < 1: orient faster)")
    print()
    print("| op | scalar | N | orient ns/elem | Eigen ns/elem | glm ns/elem | orient/Eigen |"
          " orient/glm | ≤ faster peer |")
    print("|---|---|---|---|---|---|---|---|---|")
    scalar_rows = []  # (row, orient / faster peer)
    for op, scalar, n in ops:
        o, e, g = ns(op, "orient", scalar, n), ns(op, "eigen", scalar, n), ns(op, "glm", scalar, n)
        if o is None or n in (SMALL_N, TINY_N):
            continue
        peers = [x for x in (e, g) if x is not None]
        ok = "–" if not peers else ("yes" if o <= min(peers) else "no")
        if peers:
            scalar_rows.append((f"{op} {scalar} {n}", o / min(peers)))
        print(f"| {op} | {scalar} | {n} | {fmt(o)} | {fmt(e)} | {fmt(g)} | "
              f"{fmt(o / e if e else None)} | {fmt(o / g if g else None)} | {ok} |")
    print()
    print("Batch kernels (orient/batch.hpp; best of array-of-structures and structure-of-arrays)")
    print()
    avx2_head = " cycles/elem, N = 64 → 256, AVX2 build |" if avx2_path else ""
    print("| op | scalar | N | layout | ns/elem | cycles/elem | cycles/elem at N = 256 |"
          " cycles/elem, N = 64 → 256 |" + avx2_head + " goal (cycles, float"
          + (", judged on the AVX2 build" if avx2_path else "") + ") | × scalar loop |"
          " 2 threads × 1 | % of STREAM | % of non-temporal STREAM |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|" + ("---|" if avx2_path else ""))
    for op, scalar, n in ops:
        if n in (SMALL_N, TINY_N):
            continue
        cands = [(ns(op, lib, scalar, n), lib) for lib in ("orient_batch", "orient_soa")
                 if ns(op, lib, scalar, n) is not None]
        if not cands:
            continue
        b, lib = min(cands)
        o = ns(op, "orient", scalar, n)
        mt = ns(op, "orient_soa_mt2", scalar, n)
        soa = ns(op, "orient_soa", scalar, n)
        cycles = b * ghz if ghz else None
        small = [ns(op, l, scalar, SMALL_N) for l in ("orient_batch", "orient_soa")
                 if ns(op, l, scalar, SMALL_N) is not None]
        c_small = min(small) * ghz if (small and ghz) else None
        c_marginal = marginal_cycles(per, ghz, op, scalar)
        c_avx2 = marginal_cycles(avx2, avx2_ghz, op, scalar) if avx2_path else None
        goal = CYCLE_GOALS.get(op)
        goal_txt = "–"
        judged = next((c for c in (c_avx2, c_marginal, c_small, cycles) if c is not None), None)
        if goal is not None and scalar == "float" and n == 65536:
            met = judged is not None and judged <= 1.5 * goal
            goal_txt = f"{goal:g} ({'met' if met else 'not met'})"
            goals.append((0, f"{op}, float batch, in L1, ≤ 1.5 × {goal:g} cycles per element"
                          + (" (AVX2 build)" if c_avx2 is not None else ""),
                          fmt(judged), met))
        frac = frac_nt = None
        if n == 4000000 and scalar in stream:
            frac = 100.0 * per[(op, lib, scalar, n)][1] / stream[scalar]
        if n == 4000000 and scalar in stream_nt:
            frac_nt = 100.0 * per[(op, lib, scalar, n)][1] / stream_nt[scalar]
        if op in MEMORY_BOUND and frac is not None:
            goals.append((1, f"{op}, {scalar} batch, N = 4,000,000, ≥ {STREAM_GOAL:g} % of STREAM",
                          f"{frac:.0f} %", frac >= STREAM_GOAL))
        if op in THREADED and mt and soa:
            goals.append((2, f"{op}, {scalar}, N = {n}, two threads ≥ {THREADS_GOAL:g}× one",
                          f"{soa / mt:.2f}×", soa / mt >= THREADS_GOAL))
        print(f"| {op} | {scalar} | {n} | {lib.replace('orient_', '')} | {fmt(b)} | "
              f"{fmt(cycles)} | {fmt(c_small) if n == 65536 else '–'} | "
              f"{fmt(c_marginal) if n == 65536 else '–'} | "
              + (f"{fmt(c_avx2) if n == 65536 else '–'} | " if avx2_path else "")
              + f"{goal_txt} | {fmt(o / b if o else None)} | "
              f"{fmt(soa / mt if (mt and soa) else None)} | {fmt(frac, 0)} | {fmt(frac_nt, 0)} |")
    print()
    euler = []
    for op in ("quat_to_euler_zyx", "quat_to_euler_zxz"):
        for scalar in ("float", "double"):
            for n in (65536, 4000000):
                o, e = ns(op, "orient", scalar, n), ns(op, "eigen", scalar, n)
                if o and e:
                    euler.append(f"{op} {scalar} {n}: {e / o:.2f}×")
                    goals.append((3, f"{op}, {scalar}, N = {n}, ≥ {EULER_GOAL:g}× faster than Eigen's "
                                  "eulerAngles", f"{e / o:.2f}×", e / o >= EULER_GOAL))
    if euler:
        print("quat → Euler, Eigen's toRotationMatrix().eulerAngles() time / orient's (goal ≥ 3×): "
              + "; ".join(euler))
    print()
    slower = [(row, r) for row, r in scalar_rows if r > 1.0]
    print(f"Goals (issue 5): scalar ops at most the faster peer's time: {len(scalar_rows) - len(slower)}"
          f" of {len(scalar_rows)} rows met"
          + ("; not met (orient / faster peer): "
             + ", ".join(f"{row} {r:.2f}" for row, r in slower) if slower else ""))
    print()
    print("| goal | measured | |")
    print("|---|---|---|")
    for _, goal, measured, met in sorted(goals, key=lambda g: g[0]):
        print(f"| {goal} | {measured} | {'met' if met else '**not met**'} |")
    if o2_path:
        print_o2(per, per_element(load(o2_path)[1])[0], ops, fmt)


def print_o2(per, o2, ops, fmt):
    """The batch kernels at N = 65536 built at -O2 against the main (-O3) build, per layout."""
    print()
    print("Batch kernels built at -O2 (CMake's RelWithDebInfo) against -O3 (Release), N = 65536")
    print()
    print("| op | scalar | layout | ns/elem at -O2 | ns/elem at -O3 | -O2 / -O3 |")
    print("|---|---|---|---|---|---|")
    for op, scalar, n in ops:
        if n != 65536:
            continue
        for lib in ("orient_batch", "orient_soa"):
            a, b = o2.get((op, lib, scalar, n)), per.get((op, lib, scalar, n))
            if a is None or b is None:
                continue
            print(f"| {op} | {scalar} | {lib.replace('orient_', '')} | {fmt(a[0])} | "
                  f"{fmt(b[0])} | {fmt(a[0] / b[0])} |")


if __name__ == "__main__":
    argv = sys.argv[1:]
    o2_file = None
    if "--o2" in argv:
        k = argv.index("--o2")
        if k + 1 >= len(argv):
            sys.exit(__doc__)
        o2_file = argv[k + 1]
        del argv[k:k + 2]
    if len(argv) not in (1, 2):
        sys.exit(__doc__)
    main(argv[0], argv[1] if len(argv) == 2 else None, o2_file)
