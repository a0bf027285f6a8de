add_executable(camera_bench camera_bench.cc)
target_link_libraries(camera_bench PRIVATE stereotrack::core benchmark::benchmark)
target_compile_options(camera_bench PRIVATE ${STEREOTRACK_WARNINGS})
