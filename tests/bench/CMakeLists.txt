# polygrain's micro-benchmarks, built only with -DPOLYGRAIN_BUILD_BENCHMARKS=ON. Each prints a plain table:
#   cmake --build <build> --target polygrain_bench_convex_overlap && <build>/tests/bench/polygrain_bench_convex_overlap
# -DPOLYGRAIN_NATIVE=ON compiles them with -march=native (docs/performance.md compares both).
# The convex-overlap benchmark is a hand-written timing loop (std::chrono), not Google Benchmark: it times the
# strategies on the same pairs in one process and prints their ratio, which is the number that matters.

add_executable(polygrain_bench_convex_overlap convex_overlap_bench.cpp)
target_include_directories(polygrain_bench_convex_overlap PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..) # tests/support
target_link_libraries(polygrain_bench_convex_overlap PRIVATE polygrain::polygrain)
polygrain_set_warnings(polygrain_bench_convex_overlap BOOST_OVERLAY)
# Boost 1.74's own area.hpp pulls in a deprecated Boost header, which prints a #pragma message per TU.
target_compile_definitions(polygrain_bench_convex_overlap PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)
# Timings of an unoptimised build mean nothing: use the Release flags whatever the build type.
target_compile_options(polygrain_bench_convex_overlap PRIVATE "$<$<NOT:$<CONFIG:Release>>:-O3;-DNDEBUG>")

# Integrators: cost per body-step and the measured stability limits (docs/integrators.md). ~2.5 min; --quick 35 s.
add_executable(polygrain_bench_integrators integrators_bench.cpp)
target_link_libraries(polygrain_bench_integrators PRIVATE polygrain::polygrain)
polygrain_set_warnings(polygrain_bench_integrators)
target_compile_options(polygrain_bench_integrators PRIVATE "$<$<NOT:$<CONFIG:Release>>:-O3;-DNDEBUG>")

# Whole engine: the 20×20 virtual laboratory (lab_simulation at 160 kPa, with and without the narrow phase's warm
# start), then particle-steps per second of simulation<paper_law, gear5 | velocity_verlet> on dense Voronoi packings
# (20×20, 63×63, 200×200), each with a per-stage breakdown (world vertices, broad, narrow, law, contact table,
# integrator; contour and relax()'s checks: lab only). ~7 min; --lab-only 1 min; --quick 1 min; --ordering: N = 40 000
# in three body orders (the sample's, Morton, random).
add_executable(polygrain_bench_simulation simulation_bench.cpp)
target_include_directories(polygrain_bench_simulation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..) # tests/support
target_link_libraries(polygrain_bench_simulation PRIVATE polygrain::polygrain)
polygrain_set_warnings(polygrain_bench_simulation)
target_compile_options(polygrain_bench_simulation PRIVATE "$<$<NOT:$<CONFIG:Release>>:-O3;-DNDEBUG>")

# The time-step advisor against measured stability limits, 7 packings × 3 integrators (docs/integrators.md).
# ~6 min; --quick (10×10 only, 4 bisections) ~2 min.
add_executable(polygrain_bench_time_step_margins time_step_margins.cpp)
target_include_directories(polygrain_bench_time_step_margins PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..) # tests/support
target_link_libraries(polygrain_bench_time_step_margins PRIVATE polygrain::polygrain)
polygrain_set_warnings(polygrain_bench_time_step_margins)
target_compile_options(polygrain_bench_time_step_margins PRIVATE "$<$<NOT:$<CONFIG:Release>>:-O3;-DNDEBUG>")

# The probes: one Bardet probe on a 20×20 laboratory at α4 = 25 and 100 (and its cost at the paper's α4 = 10⁴), relax()'s
# criteria, and the thread speed-up of a sweep on 1 and 2 threads (docs/performance.md). ~3 min; --quick (10×10) 30 s.
add_executable(polygrain_bench_probes probe_bench.cpp)
target_link_libraries(polygrain_bench_probes PRIVATE polygrain::polygrain)
polygrain_set_warnings(polygrain_bench_probes)
target_compile_options(polygrain_bench_probes PRIVATE "$<$<NOT:$<CONFIG:Release>>:-O3;-DNDEBUG>")

if(POLYGRAIN_NATIVE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  foreach(_bench IN ITEMS polygrain_bench_convex_overlap polygrain_bench_integrators polygrain_bench_simulation
                          polygrain_bench_time_step_margins polygrain_bench_probes)
    target_compile_options(${_bench} PRIVATE -march=native)
  endforeach()
endif()

# A campaign's tasks: their measured times at 20×20 (α4 = 100, extrapolated to 10⁴), bytes per task and a simulated
# schedule of the paper's grid on 16 … 1024 ranks (docs/cluster.md). ~6 min on 2 threads; --quick (10×10) ~1 min.
add_executable(polygrain_bench_campaign campaign_bench.cpp)
target_link_libraries(polygrain_bench_campaign PRIVATE polygrain::polygrain)
polygrain_set_warnings(polygrain_bench_campaign)
target_compile_options(polygrain_bench_campaign PRIVATE "$<$<NOT:$<CONFIG:Release>>:-O3;-DNDEBUG>")
