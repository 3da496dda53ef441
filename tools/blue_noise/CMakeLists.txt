# The optimizer of the blue-noise tables (film_config::blue_noise): a library the tests link (they
# regenerate a small table) and the strata_blue_noise command (tools/regenerate_blue_noise).
# It reads the library's reference directly, as the tests do.
add_library(strata_blue_noise_optimizer STATIC optimizer.cpp)
target_compile_options(strata_blue_noise_optimizer PRIVATE -Wall -Wextra)
target_include_directories(strata_blue_noise_optimizer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR} ${STRATA_GENERATED_DIR})
target_link_libraries(strata_blue_noise_optimizer PUBLIC strata)

add_executable(strata_blue_noise main.cpp)
target_compile_options(strata_blue_noise PRIVATE -Wall -Wextra)
set_target_properties(strata_blue_noise PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(strata_blue_noise PRIVATE strata_blue_noise_optimizer strata_app_common
                      strata_quality)
