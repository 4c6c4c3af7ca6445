find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)

# A benchmark or probe over the bench scenes, next to the binary, linked to the
# core and the libraries after its source.
function(add_bench_tool name source)
  add_executable(${name} ${source} bench_scenes.cpp)
  target_link_libraries(${name} PRIVATE clothsim_core clothsim_options ${ARGN})
  target_compile_definitions(${name} PRIVATE CLOTHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()

# The benchmark table (docs/performance.md): steps/s, realtime factor, per-stage ms and memory.
add_bench_tool(clothsim-bench clothsim_bench.cpp CLI11::CLI11 nlohmann_json::nlohmann_json)
# Google Benchmark of the step's stages.
add_bench_tool(clothsim-stage-bench stages_bench.cpp benchmark::benchmark)
# Per-stage minimum over single steps, and springs past the limit before Provot.
add_bench_tool(clothsim-stage-probe stage_probe.cpp CLI11::CLI11)
# The scaled fold frame by frame: edges through triangles, stretch, speed.
add_bench_tool(clothsim-fold-probe fold_probe.cpp CLI11::CLI11)
# The minimum and median time of single steps, for comparing two builds on a noisy host.
add_bench_tool(clothsim-substep-probe substep_probe.cpp CLI11::CLI11)
# The xpbd neighbour search's steps, timed at one state (the probe reads the solver's internals).
add_bench_tool(clothsim-search-probe search_probe.cpp CLI11::CLI11)
target_include_directories(clothsim-search-probe PRIVATE ${CMAKE_SOURCE_DIR}/core/src)
# Crossings of the scaled fold against the point self-collision check's verdict.
add_bench_tool(clothsim-crossings-probe crossings_probe.cpp CLI11::CLI11)

# The machine's own rates (vector flops, square root and division, memory
# levels, core to core): the yardstick of docs/performance.md's limit. No scenes.
add_executable(clothsim-machine-probe machine_probe.cpp)
target_link_libraries(clothsim-machine-probe PRIVATE clothsim_options CLI11::CLI11 Threads::Threads)
set_target_properties(clothsim-machine-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# It measures the machine it is built on, in that machine's widest vectors,
# as the step's kernels run (they are chosen at run time); the project's
# own flags are the baseline's, where an 8-lane vector is four SSE2 registers.
check_cxx_compiler_flag(-march=native CLOTHSIM_PROBE_HAS_MARCH_NATIVE)
if(CLOTHSIM_PROBE_HAS_MARCH_NATIVE)
  target_compile_options(clothsim-machine-probe PRIVATE -march=native)
endif()
