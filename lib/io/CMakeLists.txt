add_library(tss_io input_error.cpp atomic_file.cpp trace.cpp json.cpp trace_compare.cpp trace_sink.cpp csv_writer.cpp interrupt.cpp)
target_include_directories(tss_io PUBLIC ${PROJECT_SOURCE_DIR}/lib)
