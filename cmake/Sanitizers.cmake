# -DILPO_SANITIZE=ON builds everything with AddressSanitizer and UndefinedBehaviorSanitizer.
if(ILPO_SANITIZE)
  # No recovery: a finding fails the test that made it rather than scrolling past in the log.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
