# The paper's four Sod runs of Fig. 1 (constant h, Benz, Steinmetz-Muller,
# equal masses) and a sensitivity run: shock and contact widths, L1 errors.
sph_validation_case(NAME sod_runs
  DECKS sod.toml sod_equal_mass.toml
  SOURCES sod_runs.cpp
  REPORT sod_report.cpp
  TEST test_sod_runs.cpp
  RUN --out ${PROJECT_SOURCE_DIR}/reports/sod_runs --threads 2)
