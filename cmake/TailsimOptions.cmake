# Warning and sanitizer flags shared by every tailsim target (through tailsim_options).
add_library(tailsim_options INTERFACE)
target_compile_options(tailsim_options INTERFACE -Wall -Wextra -Wpedantic)
if(TAILSIM_WERROR)
  target_compile_options(tailsim_options INTERFACE -Werror)
endif()
if(TAILSIM_SANITIZE)
  target_compile_options(tailsim_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
    # GCC 12's flow analysis changes under the sanitizers and reports false
    # maybe-uninitialized warnings inside std::function and Catch2; the release build
    # keeps the warning on.
    -Wno-maybe-uninitialized)
  target_link_options(tailsim_options INTERFACE -fsanitize=address,undefined)
endif()
if(TAILSIM_FUZZ)
  # Coverage for libFuzzer in every tailsim object; the fuzz targets link -fsanitize=fuzzer.
  target_compile_options(tailsim_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  target_link_options(tailsim_options INTERFACE -fsanitize=address,undefined)
endif()
