add_library(tss_io input_error.cpp output_error.cpp atomic_file.cpp trace.cpp json.cpp trace_compare.cpp trace_sink.cpp csv_writer.cpp interrupt.cpp threaded_trace_sink.cpp)
tss_target_headers(tss_io)
find_package(Threads REQUIRED)
target_link_libraries(tss_io PRIVATE Threads::Threads)
