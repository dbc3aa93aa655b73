# Header-only: values in force from a time on.
add_library(tss_schedule INTERFACE)
tss_target_headers(tss_schedule)
