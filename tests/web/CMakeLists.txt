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
set(WEB_BROWSERS_STATE ${PROJECT_BINARY_DIR}/web-browsers)  # where each shared one listens
file(MAKE_DIRECTORY ${WEB_BROWSERS_STATE})
foreach(browser chromium firefox)
  if(browser STREQUAL chromium)
    set(prefix web)
    set(out ${WEB_TEST_OUT})
  else()
    set(prefix web-${browser})
    set(out ${WEB_TEST_OUT}/${browser})
  endif()
  # One browser of each kind serves its groups (shared_browser.mjs), one group at a time
  # (RESOURCE_LOCK): a launch per group cost more CPU than most groups' own work. timing
  # launches its own, for a first visit's figures; nowebgl one more, without WebGL.
  set(state ${WEB_BROWSERS_STATE}/${browser}.json)
  add_test(NAME ${prefix}.browser-start
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/shared_browser.mjs start
                   --browser ${browser} --state ${state})
  add_test(NAME ${prefix}.browser-stop
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/shared_browser.mjs stop
                   --state ${state})
  set_tests_properties(${prefix}.browser-start PROPERTIES LABELS web TIMEOUT 90
                       FIXTURES_SETUP ${prefix}.browser)
  set_tests_properties(${prefix}.browser-stop PROPERTIES LABELS web TIMEOUT 30
                       FIXTURES_CLEANUP ${prefix}.browser)
  foreach(group timing goldens input link corrupt files lessons singlefile touch dpr nowebgl
              portrait speech)
    set(command ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs
                --site ${GIMBAL_WEB_SITE} --goldens ${PROJECT_SOURCE_DIR}/screenshots
                --out ${out} --only ${group} --browser ${browser})
    if(NOT group STREQUAL timing)
      list(APPEND command --shared ${state})
    endif()
    add_test(NAME ${prefix}.${group} COMMAND ${command})
    # COST: ctest -j starts the long tests first (before it has timings of its own), so that
    # the short ones fill the other slots instead of waiting at the end.
    set_tests_properties(${prefix}.${group} PROPERTIES LABELS web TIMEOUT 300 COST 30)
    if(NOT group STREQUAL timing)
      set_tests_properties(${prefix}.${group} PROPERTIES FIXTURES_REQUIRED ${prefix}.browser
                           RESOURCE_LOCK ${prefix}.browser)
    endif()
  endforeach()
endforeach()
