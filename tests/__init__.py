"""The test suite; ``tests/<package>/`` holds the tests of ``cdpr_design.<package>``."""
