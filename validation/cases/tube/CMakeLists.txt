# An expanding OFHC copper tube that fractures by the Johnson-Cook damage
# model (issue 18): the first-fracture bore radius against the uniform-tube
# bound of the same laws (tube_case.hpp), with and without the tensor
# artificial stress and with the normalised velocity gradient.
sph_validation_case(NAME tube
  DECKS expanding_tube.toml
  SOURCES tube_case.cpp
  REPORT tube_report.cpp
  TEST test_tube_case.cpp
  RUN --out ${PROJECT_SOURCE_DIR}/reports/tube --threads 2)
