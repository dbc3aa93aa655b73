if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tss/main.cpp)
  add_executable(tss tss/main.cpp)
  target_link_libraries(tss PRIVATE tss_runner tss_sweep CLI11::CLI11)

  # `tss --version`: the project version and the git description, refreshed on every build.
  set(TSS_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/tss_version.hpp)
  add_custom_target(tss_version
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
            -DOUT=${TSS_VERSION_HEADER} -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
    BYPRODUCTS ${TSS_VERSION_HEADER}
    VERBATIM)
  add_dependencies(tss tss_version)
  target_include_directories(tss PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
  install(TARGETS tss EXPORT tssTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
