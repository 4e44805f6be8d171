"""The sections of appear's report (scripts/report), one module per section.

Every section is independent: it runs the shipped verbs and host tools itself, into its own
folder of the report, reads their --json and CSV, and never reads what another section wrote.
"""
