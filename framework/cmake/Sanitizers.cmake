# Sanitizer builds (tools/run-sanitizers.sh, docs/reliability.md).
#   -DIMANAV_SANITIZE=address,undefined   ASan + UBSan, every undefined-
#                                         behaviour finding ends the program
#   -DIMANAV_SANITIZE=thread              TSan
# Every target of the project is instrumented (directory-wide options, not
# exported: an out-of-tree plugin builds as its author chooses). Tests that
# count heap allocations use the sanitizer's allocator hooks instead of
# replacing malloc (IMANAV_SANITIZER_BUILD, tests/alloc_counter.cpp).
set(IMANAV_SANITIZE "" CACHE STRING "sanitizers to build with: address,undefined, address, undefined or thread (empty: none)")
if(IMANAV_SANITIZE)
  if(NOT IMANAV_SANITIZE MATCHES "^(address,undefined|undefined,address|address|undefined|thread)$")
    message(FATAL_ERROR "IMANAV_SANITIZE must be address,undefined, address, undefined or thread (is '${IMANAV_SANITIZE}')")
  endif()
  add_compile_options(-fsanitize=${IMANAV_SANITIZE} -fno-omit-frame-pointer)
  if(IMANAV_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  add_link_options(-fsanitize=${IMANAV_SANITIZE})
  add_compile_definitions(IMANAV_SANITIZER_BUILD=1)
  message(STATUS "imanav: sanitizers ${IMANAV_SANITIZE}")
endif()
