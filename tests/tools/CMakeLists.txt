# The Python behind the README's 3-seed tables and targets (tools/seed_stats.py,
# tools/targets_table.py) and the tuning tools' tables (tools/pooled_table.py), on suite
# folders made up so that every figure is known.
add_test(NAME tools.seed_stats
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/seed_stats_test.py ${CMAKE_SOURCE_DIR}/tools)
set_tests_properties(tools.seed_stats PROPERTIES LABELS unit TIMEOUT 60)
