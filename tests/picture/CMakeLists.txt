# The picture in order (src/picture): a widget's edit is drawn in its own
# frame, through the real panel and the lab core; and ImGui's commands past
# 16-bit indices drawn where they are. OSMesa gives the GL context, in-process.
add_executable(gimbal_picture_tests test_same_frame.cpp test_imgui_vertex_offset.cpp test_interactive_aa.cpp)
target_link_libraries(gimbal_picture_tests PRIVATE gimbal_picture gimbal_app_lib gimbal_headless_context gimbal_assets
                                                   GTest::gtest_main)
gimbal_warnings(gimbal_picture_tests)
gimbal_gtests(gimbal_picture_tests PREFIX "picture." PROPERTIES LABELS render)

# The layout for the back of a hall: text sizes, no overlaps, no scrolling
# panel, over every preset and tour step. No GL: the overlay's boxes and the
# panel's windows are ImGui's.
add_executable(gimbal_layout_tests test_layout.cpp)
target_link_libraries(gimbal_layout_tests PRIVATE gimbal_picture gimbal_app_lib GTest::gtest_main)
gimbal_warnings(gimbal_layout_tests)
gimbal_gtests(gimbal_layout_tests PREFIX "layout.")
if(GIMBAL_SANITIZE)
  # Two sweeps of the same code over 25 sizes and scales: the sanitized run
  # checks that code's memory through the other layout tests and the goldens,
  # and keeps its time for what only it finds.
  set_tests_properties(layout.gimbal_layout_tests PROPERTIES ENVIRONMENT_MODIFICATION
    "GTEST_FILTER=set:-Layout.NothingOverlapsOnAnySceneSizeOrScale:Layout.ThePanelNeverScrolls")
endif()

# Body text at 7:1 or more in both themes, on rendered pixels (OSMesa).
add_executable(gimbal_contrast_tests test_contrast.cpp)
target_link_libraries(gimbal_contrast_tests PRIVATE gimbal_picture gimbal_app_lib gimbal_headless_context gimbal_assets
                                                    GTest::gtest_main)
gimbal_warnings(gimbal_contrast_tests)
gimbal_gtests(gimbal_contrast_tests PREFIX "contrast." PROPERTIES LABELS render)
if(GIMBAL_SANITIZE)
  # Contrast is a property of the pixels, the same in both builds; the
  # sanitized run draws the dark theme's pictures and leaves the light
  # theme's (the same code with other colours) to the normal run.
  set_tests_properties(contrast.gimbal_contrast_tests PROPERTIES ENVIRONMENT_MODIFICATION
    "GTEST_FILTER=set:-*/light")
endif()
