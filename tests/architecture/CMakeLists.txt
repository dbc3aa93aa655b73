# No module of lib/ includes a header of a higher layer (docs/architecture.md#layer-order).
add_test(NAME tss_architecture_layers_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME tss_architecture_layers_selftest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_selftest.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${CMAKE_CURRENT_BINARY_DIR}/selftest)
