# demefg_report: renders the studies of demefg_cases to markdown, CSV and SVG (gnuplot).
# Included from the project root ("reports/report.hpp"); only cases/cli links it.
add_library(demefg_report STATIC report.cpp figure.cpp test_requirements.cpp)
target_include_directories(demefg_report PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${PROJECT_BINARY_DIR})
target_link_libraries(demefg_report PUBLIC demefg_cases)
