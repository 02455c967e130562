# The Taylor bar (issue 18): an OFHC copper rod on a rigid wall at 190 m/s in
# 3D (a quarter under two symmetry planes) and in RZ, Johnson-Cook strength; final length
# and foot diameter against the measured shot (Johnson & Cook 1983).
sph_validation_case(NAME taylor
  DECKS taylor_bar_3d.toml taylor_bar_rz.toml
  SOURCES taylor_case.cpp
  REPORT taylor_report.cpp
  TEST test_taylor.cpp
  RUN --out ${PROJECT_SOURCE_DIR}/reports/taylor --threads 2
  RUN ${PROJECT_SOURCE_DIR}/cases/taylor_bar_rz.toml --out ${PROJECT_SOURCE_DIR}/reports/taylor_rz --threads 2)
