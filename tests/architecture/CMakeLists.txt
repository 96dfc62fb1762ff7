# The layer check of cmake/SignwrightLayers.cmake (docs/architecture.md): the fixture tree
# configures as it is, and refuses each link against the graph with the link named.
function(architecture_case name link expected)
  set(build ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_test(NAME Architecture.${name}
           COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/fixture -B ${build}
                   -DSIGNWRIGHT_CMAKE_DIR=${PROJECT_SOURCE_DIR}/cmake -DLINK=${link})
  set_tests_properties(Architecture.${name} PROPERTIES LABELS unit
                       PASS_REGULAR_EXPRESSION "${expected}")
endfunction()

architecture_case(TheGraphAsDesignedConfigures "" "Generating done")
architecture_case(TheKernelCannotLinkTheLexicon "kernel_lib@lexicon_lib"
                  "kernel_lib \\(kernel\\) links lexicon_lib \\(lexicon\\), which is not below it")
architecture_case(TheLexiconCannotLinkAPlugin "lexicon_lib@plugins_lib"
                  "lexicon_lib \\(lexicon\\) links plugins_lib \\(plugins\\)")
architecture_case(PluginsCannotLinkDevices "plugins_lib@devices_lib"
                  "plugins_lib \\(plugins\\) links devices_lib \\(devices\\)")
architecture_case(DevicesCannotLinkTheAppLayerThroughAnAlias "devices_lib@Fixture::app"
                  "devices_lib \\(devices\\) links app_lib \\(ui/app\\)")
architecture_case(TheAppLayerCannotLinkAFrontEnd "app_lib@cli_lib"
                  "app_lib \\(ui/app\\) links cli_lib \\(ui/cli\\)")
architecture_case(TheFrontEndsDoNotLinkEachOther "cli_lib@editor_lib"
                  "cli_lib \\(ui/cli\\) links editor_lib \\(ui/editor\\)")
architecture_case(OnlyTheEditorUsesQt "app_lib@Qt6::Core"
                  "app_lib \\(ui/app\\) links Qt6::Core: only ui/editor may use Qt")
