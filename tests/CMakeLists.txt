# One test folder per module. Verification tests (closed forms, published references) carry the
# label "verification", unit tests the label "unit"; tests longer than ~10 s add "slow".
foreach(module core io history flows reference particles dem mesh fem recovery coupling validity sim app)
  add_subdirectory(${module})
endforeach()
