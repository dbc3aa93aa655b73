# `cmake --install` gives a package another project can use (find_package(tss)).
set(TSS_CONSUMER_ARGS -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
if(TSS_SANITIZE)
  # The installed libraries are instrumented: the consumer links the sanitizer runtimes too.
  list(APPEND TSS_CONSUMER_ARGS "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
add_test(NAME tss_install_consumer_test
         COMMAND ${CMAKE_COMMAND} -E env CMAKE=${CMAKE_COMMAND}
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/check_install.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/work ${TSS_CONSUMER_ARGS})
