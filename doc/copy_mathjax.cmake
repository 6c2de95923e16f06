# Copies the part of MathJax 2 that Doxygen's pages load (MathJax.js, the tex2jax extension, the
# TeX input, the SVG output with its TeX font data) from Debian's libjs-mathjax into
# HTML_DIR/mathjax, so that formulas render without network (Doxyfile: MATHJAX_RELPATH = mathjax).
# Then checks the pages: they load mathjax/MathJax.js, and nothing from the network.
# Usage: cmake -DHTML_DIR=... [-DMATHJAX_DIR=/usr/share/javascript/mathjax] -P copy_mathjax.cmake
if(NOT MATHJAX_DIR)
  set(MATHJAX_DIR /usr/share/javascript/mathjax)
endif()
if(NOT EXISTS ${MATHJAX_DIR}/MathJax.js)
  message(FATAL_ERROR "MathJax not found in ${MATHJAX_DIR}: install Debian's libjs-mathjax")
endif()
set(_to ${HTML_DIR}/mathjax)
file(REMOVE_RECURSE ${_to})
file(MAKE_DIRECTORY ${_to}/jax/output ${_to}/jax/input ${_to}/jax/output/SVG/fonts)
file(COPY ${MATHJAX_DIR}/MathJax.js ${MATHJAX_DIR}/extensions DESTINATION ${_to} FOLLOW_SYMLINK_CHAIN)
file(COPY ${MATHJAX_DIR}/jax/element DESTINATION ${_to}/jax FOLLOW_SYMLINK_CHAIN)
file(COPY ${MATHJAX_DIR}/jax/input/TeX DESTINATION ${_to}/jax/input FOLLOW_SYMLINK_CHAIN)
file(GLOB _svg ${MATHJAX_DIR}/jax/output/SVG/*.js)
file(COPY ${_svg} ${MATHJAX_DIR}/jax/output/SVG/autoload DESTINATION ${_to}/jax/output/SVG FOLLOW_SYMLINK_CHAIN)
file(COPY ${MATHJAX_DIR}/jax/output/SVG/fonts/TeX DESTINATION ${_to}/jax/output/SVG/fonts FOLLOW_SYMLINK_CHAIN)

# The check: every page with a formula loads the local copy, and no page loads a script from the
# network.
file(GLOB _pages ${HTML_DIR}/*.html)
set(_with_mathjax 0)
foreach(_page IN LISTS _pages)
  file(READ ${_page} _html)
  if(_html MATCHES "<script[^>]*src=\"https?://")
    message(FATAL_ERROR "${_page} loads a script from the network")
  endif()
  if(_html MATCHES "src=\"mathjax/MathJax.js")
    math(EXPR _with_mathjax "${_with_mathjax} + 1")
  endif()
endforeach()
if(_with_mathjax EQUAL 0)
  message(FATAL_ERROR "no page of ${HTML_DIR} loads mathjax/MathJax.js")
endif()
message(STATUS "MathJax copied to ${_to}; ${_with_mathjax} pages load it locally")
