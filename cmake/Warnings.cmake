# Warnings are errors everywhere; sanitizers in Debug (or with -DASBAL_SANITIZE=ON).
add_library(asbal_options INTERFACE)
target_compile_options(asbal_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)
# -O1, as AddressSanitizer's documentation advises: at -O0 the engine's Eigen code runs about 100 times
# slower than release and the sanitized tests took most of CI's time (the dynamic-modulus CLI test:
# 408 s CPU at -O0, 39 s at -O1).
if(ASBAL_SANITIZE)
  target_compile_options(asbal_options INTERFACE -O1 -fno-optimize-sibling-calls
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(asbal_options INTERFACE -fsanitize=address,undefined)
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(asbal_options INTERFACE -O3)
endif()
