#!/usr/bin/python3
"""In-process A/B for a code change too small for this VM's noise (bench/log.md, 2026-12-18d).

Two binaries measured in turns (bench/ab_compare.sh) differ by a few per cent on this VM
with the same code (the same binary against itself: 1.021 / 1.011 over 10 rounds), as its
placement drifts between runs. This instead puts both variants in one
binary and switches between them every N steps of one `hydem bench` run, so both see the
same phases of the machine; each thread count then prints the variants' rates and their
ratio. With no variant code the ratio stayed within 0.993-1.011 (runs of 20,000-40,000 steps).

Patches the tree it is run in (use a scratch worktree, never commit the result):

    git worktree add /tmp/ab HEAD && cd /tmp/ab
    /usr/bin/python3 bench/inprocess_ab.py
    # guard the variant's code with `if (parallel::g_variant == 1)` (core/parallel.hpp)
    bash tools/build.sh
    HYDEM_AB=100 build/hydem bench --hydrates 0 --steps 40000

Results stay bit-identical only if the variant does (a hint such as a prefetch, an order
that no sum depends on): check the bench's "bit-identical" line. A variant measured this
way is measured in this binary's code layout; confirm a kept change with
bench/ab_compare.sh on the final build.
"""
import pathlib
import sys

root = pathlib.Path(__file__).resolve().parent.parent


def patch(rel, old, new):
    path = root / rel
    text = path.read_text()
    if new in text:
        return
    if old not in text:
        sys.exit(f"inprocess_ab.py: {rel}: the anchor it patches is gone; update this script:\n{old}")
    path.write_text(text.replace(old, new, 1))


patch("solver/core/parallel.hpp", "namespace hydem::parallel {\n",
      "namespace hydem::parallel {\n\n// inprocess_ab.py: the variant the bench runs now (0 or 1).\ninline int g_variant = 0;\n")
patch("solver/app/cmd_bench.cpp",
      """  const auto t0 = clock::now();
  for (std::uint64_t k = 0; k < steps; ++k) {
    sim.pipeline.step(sim.world);""",
      """  // inprocess_ab.py: variants 0 and 1 in turns of HYDEM_AB steps.
  static const int ab_chunk = [] { const char* e = std::getenv("HYDEM_AB"); return e ? std::atoi(e) : 0; }();
  double ab_secs[2] = {0, 0};
  std::uint64_t ab_steps[2] = {0, 0};
  auto ab_t = clock::now();
  const auto t0 = clock::now();
  for (std::uint64_t k = 0; k < steps; ++k) {
    if (ab_chunk > 0 && k % ab_chunk == 0) {
      const auto now = clock::now();
      if (k > 0) {
        ab_secs[parallel::g_variant] += std::chrono::duration<double>(now - ab_t).count();
        ab_steps[parallel::g_variant] += ab_chunk;
      }
      parallel::g_variant = int((k / ab_chunk) % 2);
      ab_t = now;
    }
    sim.pipeline.step(sim.world);""")
patch("solver/app/cmd_bench.cpp",
      """  const double secs = std::chrono::duration<double>(clock::now() - t0 - sampling).count();
""",
      """  const double secs = std::chrono::duration<double>(clock::now() - t0 - sampling).count();
  if (ab_chunk > 0) {
    ab_secs[parallel::g_variant] += std::chrono::duration<double>(clock::now() - ab_t).count();
    ab_steps[parallel::g_variant] += steps % ab_chunk ? steps % ab_chunk : ab_chunk;
    const double r0 = ab_steps[0] / ab_secs[0], r1 = ab_steps[1] / ab_secs[1];
    std::fprintf(stderr, "AB threads %d: variant0 %.1f steps/s  variant1 %.1f steps/s  ratio %.4f\\n", threads, r0,
                 r1, r1 / r0);
    parallel::g_variant = 0;
  }
""")
patch("solver/app/cmd_bench.cpp", "#include <chrono>\n", "#include <chrono>\n#include <cstdlib>\n")
print("inprocess_ab.py: patched core/parallel.hpp and app/cmd_bench.cpp; guard a variant with "
      "`parallel::g_variant == 1`, build, run with HYDEM_AB=100")
