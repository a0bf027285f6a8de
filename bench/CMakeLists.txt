add_executable(camera_bench camera_bench.cc)
target_link_libraries(camera_bench PRIVATE stereotrack::core benchmark::benchmark)
target_compile_options(camera_bench PRIVATE ${STEREOTRACK_WARNINGS})

add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE stereotrack::pen stereotrack::sim benchmark::benchmark)
target_compile_options(render_bench PRIVATE ${STEREOTRACK_WARNINGS})

add_executable(pen_bench pen_bench.cc)
target_link_libraries(pen_bench PRIVATE stereotrack::pen benchmark::benchmark)
target_compile_options(pen_bench PRIVATE ${STEREOTRACK_WARNINGS})

add_executable(ball_bench ball_bench.cc)
target_link_libraries(ball_bench PRIVATE stereotrack::ball benchmark::benchmark)
target_compile_options(ball_bench PRIVATE ${STEREOTRACK_WARNINGS})

add_executable(matcher_bench matcher_bench.cc)
target_link_libraries(matcher_bench PRIVATE stereotrack::detect benchmark::benchmark)
target_compile_options(matcher_bench PRIVATE ${STEREOTRACK_WARNINGS})

add_executable(planes_bench planes_bench.cc)
target_link_libraries(planes_bench PRIVATE stereotrack::planes benchmark::benchmark)
target_compile_options(planes_bench PRIVATE ${STEREOTRACK_WARNINGS})

add_executable(markerpen_bench markerpen_bench.cc)
target_link_libraries(markerpen_bench PRIVATE stereotrack::markerpen benchmark::benchmark)
target_compile_options(markerpen_bench PRIVATE ${STEREOTRACK_WARNINGS})
