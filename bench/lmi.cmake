# LMI synthesis (Lemma 2.1.1) and its verification: build/bench/bench_lmi.
arclmi_add_benchmark(bench_lmi
  SOURCES bench_lmi.cpp
  LIBS arclmi_lmi)
