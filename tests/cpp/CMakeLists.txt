add_executable(test_params test_params.cpp)
target_link_libraries(test_params PRIVATE p3p::p3p)
target_compile_options(test_params PRIVATE -Wall -Wextra -Wpedantic -Werror)
add_test(NAME test_params COMMAND test_params)
