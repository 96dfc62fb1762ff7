# The lexicon: SQLite store (and the shared lexicon on PostgreSQL, through libpq) of hand configurations, postures, facial signals, gestures and signs
# (no Qt), and the default lexicon compiled from the JSON text in data/ at build time.
find_package(SQLite3 REQUIRED)
find_package(PostgreSQL REQUIRED)

file(GLOB lexicon_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(signwright_lexicon STATIC ${lexicon_sources})
add_library(Signwright::lexicon ALIAS signwright_lexicon)
target_include_directories(signwright_lexicon
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(signwright_lexicon PUBLIC Signwright::kernel PRIVATE SQLite::SQLite3 PostgreSQL::PostgreSQL)
target_compile_definitions(signwright_lexicon PRIVATE
  SIGNWRIGHT_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}")
signwright_warnings(signwright_lexicon)

# The default lexicon: the reviewable JSON text in data/ compiled into a database at build time,
# installed beside the program (share/signwright/) and copied to the user's data directory on
# first use.
add_executable(signwright-lexicon-compile ${CMAKE_CURRENT_SOURCE_DIR}/tools/compile_lexicon.cpp)
target_link_libraries(signwright-lexicon-compile PRIVATE signwright_lexicon)
signwright_warnings(signwright-lexicon-compile)

file(GLOB default_lexicon_data CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/*.json)
list(SORT default_lexicon_data)
set(SIGNWRIGHT_DEFAULT_LEXICON_FILE ${PROJECT_BINARY_DIR}/share/signwright/default-lexicon.sqlite
    CACHE INTERNAL "The default lexicon database built from lexicon/data")
add_custom_command(
  OUTPUT ${SIGNWRIGHT_DEFAULT_LEXICON_FILE}
  COMMAND signwright-lexicon-compile ${SIGNWRIGHT_DEFAULT_LEXICON_FILE} ${default_lexicon_data}
  DEPENDS signwright-lexicon-compile ${default_lexicon_data}
  COMMENT "Compiling the default lexicon from lexicon/data"
  VERBATIM)
add_custom_target(signwright_default_lexicon ALL DEPENDS ${SIGNWRIGHT_DEFAULT_LEXICON_FILE})
install(FILES ${SIGNWRIGHT_DEFAULT_LEXICON_FILE} DESTINATION ${CMAKE_INSTALL_DATADIR}/signwright)
