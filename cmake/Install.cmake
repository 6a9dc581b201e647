# Installing glim like any command-line tool: `cmake --install build [--prefix P]` puts the
# binary, glim(1), the shell completions and the documentation in the GNUInstallDirs layout,
# and the Debian package (cmake/Packaging.cmake) is made from the same rules.
# Only what is listed here installs: the tests, benches, tools and static libraries have no
# install rules.
include(GNUInstallDirs)
# Directories the rules create are world-readable whatever the umask of whoever packages.
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
  OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# zsh has no single upstream directory for packaged completions: vendor-completions is
# Debian's (zsh-common puts /usr/share/zsh/vendor-completions on every user's fpath); other
# systems may want zsh/site-functions.
set(GLIM_INSTALL_ZSH_COMPLETIONDIR "${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions" CACHE STRING
  "Where the zsh completion _glim installs, relative to the prefix")
# bash-completion loads share/bash-completion/completions/<command> on first use, under every
# directory of XDG_DATA_DIRS (/usr/local/share and /usr/share by default).
set(GLIM_INSTALL_BASH_COMPLETIONDIR "${CMAKE_INSTALL_DATADIR}/bash-completion/completions")

if(TARGET glim)
  install(TARGETS glim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# The man page carries the project's version.
configure_file(${PROJECT_SOURCE_DIR}/docs/man/glim.1.in ${PROJECT_BINARY_DIR}/man/glim.1 @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/man/glim.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

install(FILES tools/completion/glim.bash DESTINATION ${GLIM_INSTALL_BASH_COMPLETIONDIR} RENAME glim)
install(FILES tools/completion/_glim DESTINATION ${GLIM_INSTALL_ZSH_COMPLETIONDIR})

# The documentation keeps the source tree's layout, so that README.md's links resolve.
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
  FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.svg"
  PATTERN "man" EXCLUDE)
install(FILES grammar/GRAMMAR.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/grammar)
# Scenes, models and their notes only: images rendered beside an example are not installed.
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples
  FILES_MATCHING PATTERN "*.glim" PATTERN "*.c" PATTERN "*.gltf" PATTERN "*.glb" PATTERN "*.bin"
  PATTERN "*.md" PATTERN "*.py")

include(${PROJECT_SOURCE_DIR}/cmake/Packaging.cmake)

# The installation checked end to end (tests/install/install_test.sh): install into a scratch
# prefix, render with the installed binary, lint the man page, parse and try the completions,
# build the .deb. A check whose tool is missing reports SKIPPED (exit 77), never a pass.
if(BUILD_TESTING AND TARGET glim)
  enable_testing()
  set(glim_install_test ${PROJECT_SOURCE_DIR}/tests/install/install_test.sh)
  set(glim_install_test_config ${PROJECT_BINARY_DIR}/install-test.conf)
  file(CONFIGURE OUTPUT ${glim_install_test_config} @ONLY CONTENT "\
source_dir='@PROJECT_SOURCE_DIR@'
build_dir='@PROJECT_BINARY_DIR@'
work_dir='@PROJECT_BINARY_DIR@/install-test'
deb_dir='@PROJECT_BINARY_DIR@/install-test-deb'
version='@PROJECT_VERSION@'
cmake='@CMAKE_COMMAND@'
cpack='@CMAKE_CPACK_COMMAND@'
bindir='@CMAKE_INSTALL_BINDIR@'
mandir='@CMAKE_INSTALL_MANDIR@'
docdir='@CMAKE_INSTALL_DOCDIR@'
bash_completiondir='@GLIM_INSTALL_BASH_COMPLETIONDIR@'
zsh_completiondir='@GLIM_INSTALL_ZSH_COMPLETIONDIR@'
")
  add_test(NAME install.prefix COMMAND bash ${glim_install_test} prefix ${glim_install_test_config})
  set_tests_properties(install.prefix PROPERTIES FIXTURES_SETUP glim_installed)
  foreach(check man_lint man_matches_help bash_completion bash_completion_package zsh_completion)
    add_test(NAME install.${check} COMMAND bash ${glim_install_test} ${check} ${glim_install_test_config})
    set_tests_properties(install.${check} PROPERTIES FIXTURES_REQUIRED glim_installed SKIP_RETURN_CODE 77)
  endforeach()
  add_test(NAME install.deb COMMAND bash ${glim_install_test} deb ${glim_install_test_config})
  set_tests_properties(install.deb PROPERTIES SKIP_RETURN_CODE 77)
endif()
