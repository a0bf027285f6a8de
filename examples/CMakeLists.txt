# Small programs that use stereotrack from outside: built with the project, installed nowhere.
add_executable(stream_client stream_client.cc)
target_compile_options(stream_client PRIVATE ${STEREOTRACK_WARNINGS})
