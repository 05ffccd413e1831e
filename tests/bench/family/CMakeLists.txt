# make_family_hand: one hand of the tests' family (tests/support/hand_family.h) as a skinned glTF
# file with blended weights, for `handrig autorig` and `handrig quality` (README.md, "DFFD against
# linear blend skinning").
add_executable(make_family_hand make_family_hand.cpp)
target_link_libraries(make_family_hand PRIVATE handrig_test_support)
target_compile_definitions(make_family_hand PRIVATE HANDRIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
