# Google Benchmark programs: speed is measured here and by `ladderflow eval`,
# never by timed tests.
find_package(benchmark REQUIRED)
add_executable(ladderflow_bench_stages bench_stages.cpp bench_io.cpp)
target_link_libraries(ladderflow_bench_stages PRIVATE ladderflow_framework benchmark::benchmark)
target_compile_definitions(ladderflow_bench_stages PRIVATE LADDERFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(ladderflow_bench_stages ladderflow_io ladderflow_io_pcl ladderflow_filters ladderflow_features ladderflow_registration ladderflow_registration_fpfh)
# The stages of issue #10 beside the library ways they replace.
add_executable(ladderflow_bench_speed bench_speed.cpp)
target_link_libraries(ladderflow_bench_speed PRIVATE ladderflow_framework benchmark::benchmark)
target_compile_definitions(ladderflow_bench_speed PRIVATE LADDERFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(ladderflow_bench_speed ladderflow_io ladderflow_filters)
