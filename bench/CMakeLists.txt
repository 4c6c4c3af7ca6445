find_package(benchmark REQUIRED)

# The benchmark table (docs/performance.md): steps/s, realtime factor, per-stage ms and memory.
add_executable(clothsim-bench clothsim_bench.cpp bench_scenes.cpp)
target_link_libraries(clothsim-bench PRIVATE clothsim_core clothsim_options CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(clothsim-bench PRIVATE CLOTHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(clothsim-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Google Benchmark of the step's stages.
add_executable(clothsim-stage-bench stages_bench.cpp bench_scenes.cpp)
target_link_libraries(clothsim-stage-bench PRIVATE clothsim_core clothsim_options benchmark::benchmark)
target_compile_definitions(clothsim-stage-bench PRIVATE CLOTHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(clothsim-stage-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Per-stage minimum over single steps, and springs past the limit before Provot.
add_executable(clothsim-stage-probe stage_probe.cpp bench_scenes.cpp)
target_link_libraries(clothsim-stage-probe PRIVATE clothsim_core clothsim_options CLI11::CLI11)
target_compile_definitions(clothsim-stage-probe PRIVATE CLOTHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(clothsim-stage-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The machine's own rates (vector flops, square root and division, memory
# levels, core to core): the yardstick of docs/performance.md's limit.
find_package(Threads REQUIRED)
add_executable(clothsim-machine-probe machine_probe.cpp)
target_link_libraries(clothsim-machine-probe PRIVATE clothsim_options CLI11::CLI11 Threads::Threads)
set_target_properties(clothsim-machine-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The scaled fold frame by frame: edges through triangles, stretch, speed.
add_executable(clothsim-fold-probe fold_probe.cpp bench_scenes.cpp)
target_link_libraries(clothsim-fold-probe PRIVATE clothsim_core clothsim_options CLI11::CLI11)
target_compile_definitions(clothsim-fold-probe PRIVATE CLOTHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(clothsim-fold-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Crossings of the scaled fold against the point self-collision check's verdict.
add_executable(clothsim-crossings-probe crossings_probe.cpp bench_scenes.cpp)
target_link_libraries(clothsim-crossings-probe PRIVATE clothsim_core clothsim_options CLI11::CLI11)
target_compile_definitions(clothsim-crossings-probe PRIVATE CLOTHSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(clothsim-crossings-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
