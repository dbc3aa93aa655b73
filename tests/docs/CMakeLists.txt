# Every citation of docs/<file>.md[#anchor] in the repository resolves (docs/architecture.md).
add_test(NAME tss_docs_links_test
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links.sh ${PROJECT_SOURCE_DIR})
add_test(NAME tss_docs_links_selftest
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links_selftest.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_links.sh ${CMAKE_CURRENT_BINARY_DIR}/selftest)
