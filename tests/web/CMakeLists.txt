# The browser's page (make web builds it into build-web/site/) in Debian's headless Chromium
# and Firefox, driven by puppeteer-core (tests/web/README.md). Each group of run.mjs is its own
# test in each browser, labelled web: web.GROUP in Chromium, web-firefox.GROUP in Firefox (its
# failures' images, of the same names, in a folder of their own). make test builds the page
# before it runs them.
find_program(NODE_EXECUTABLE node REQUIRED)
find_program(CHROMIUM_EXECUTABLE chromium REQUIRED)
find_program(FIREFOX_EXECUTABLE firefox-esr REQUIRED)
find_program(XVFB_EXECUTABLE Xvfb REQUIRED)  # Firefox's GL probe needs an X display (browser.mjs)
set(GIMBAL_WEB_SITE ${PROJECT_SOURCE_DIR}/build-web/site CACHE PATH "The page `make web` builds")
set(WEB_TEST_OUT ${PROJECT_BINARY_DIR}/web-test-out)  # actual and diff images of failures
foreach(browser chromium firefox)
  if(browser STREQUAL chromium)
    set(prefix web)
    set(out ${WEB_TEST_OUT})
  else()
    set(prefix web-${browser})
    set(out ${WEB_TEST_OUT}/${browser})
  endif()
  foreach(group timing goldens input link corrupt files lessons singlefile touch dpr nowebgl
              portrait speech)
    add_test(NAME ${prefix}.${group}
             COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs
                     --site ${GIMBAL_WEB_SITE} --goldens ${PROJECT_SOURCE_DIR}/screenshots
                     --out ${out} --only ${group} --browser ${browser})
    # COST: ctest -j starts the long tests first (before it has timings of its own), so that
    # the short ones fill the other slots instead of waiting at the end.
    set_tests_properties(${prefix}.${group} PROPERTIES LABELS web TIMEOUT 300 COST 30)
  endforeach()
endforeach()
