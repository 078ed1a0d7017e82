# (filled by the reports tests)
