# The page's browser tests (label web): the page is built by em++ in a tree
# of its own (scripts/web, build/web), so this desktop build only runs them,
# and only when told where the page is:
#   cmake -DGIMBAL_WEB_PAGE_DIR=$PWD/build/web/page ...
# web.page opens it in one headless Chromium (SwiftShader) and compares its
# shots with tests/golden/web under golden_check --rule web and with the
# desktop's _ui goldens under --rule web-desktop (test_page.py). Both tests
# need chromium (scripts/deps.sh); without GIMBAL_WEB_PAGE_DIR neither is
# registered.
if(GIMBAL_WEB_PAGE_DIR)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME web.page
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_page.py ${GIMBAL_WEB_PAGE_DIR}
      ${PROJECT_SOURCE_DIR}/tests/golden/web ${PROJECT_SOURCE_DIR}/tests/golden $<TARGET_FILE:golden_check>
      ${CMAKE_CURRENT_BINARY_DIR}/out $<TARGET_FILE:gimbal-render>)
  # About 45 s, the longest test of the run: started first, beside the rest.
  set_tests_properties(web.page PROPERTIES LABELS web TIMEOUT 600 COST 10000)
  add_test(NAME web.browser_self_test COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser.py --self-test)
  set_tests_properties(web.browser_self_test PROPERTIES LABELS web TIMEOUT 120)
endif()
