# Warnings are errors everywhere; sanitizers in Debug (or with -DASBAL_SANITIZE=ON).
add_library(asbal_options INTERFACE)
target_compile_options(asbal_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
if(ASBAL_SANITIZE)
  target_compile_options(asbal_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(asbal_options INTERFACE -fsanitize=address,undefined)
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(asbal_options INTERFACE -O3)
endif()
