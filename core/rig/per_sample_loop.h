#pragma once
// FINLAB_PER_SAMPLE_LOOP marks a function whose loop hands every sample of a stream to
// AcquisitionPipeline::process (inline): the acquisition loop's, the benchmark's. With GCC on
// x86-64 it is compiled twice, for any x86-64 (SSE2, the distribution's baseline) and for AVX2,
// and the processor picks one when the program loads (target_clones, an ifunc). In the AVX2 copy
// a sample takes about 9 % fewer instructions (three-operand forms, fewer register copies and
// shuffles) and about 9 % less time (docs/BENCHMARKS.md, tenth round).
//
// AVX2 without FMA: the compiler cannot fuse a * b + c into one rounding then, so both copies give
// the same numbers to the bit; tst_rig_core checks that on a machine that has AVX2, with the same
// target (FINLAB_PER_SAMPLE_WIDE_TARGET, one feature's name: it is also what
// __builtin_cpu_supports asks for). Not with Clang, which wants the attribute on every
// declaration of a function, nor where there are no ifuncs (GCC's clones need them: Linux).
#if defined(__x86_64__) && defined(__linux__) && defined(__GNUC__) && !defined(__clang__)
#define FINLAB_PER_SAMPLE_WIDE_TARGET "avx2"
#define FINLAB_PER_SAMPLE_LOOP [[gnu::target_clones(FINLAB_PER_SAMPLE_WIDE_TARGET, "default")]]
#else
#define FINLAB_PER_SAMPLE_LOOP
#endif
