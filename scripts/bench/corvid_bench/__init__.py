"""corvid-bench: run suites of planning problems against planner configurations.

Modules: suite (the YAML suite and its list of runs), runner (the pool of limited, isolated
runs), records (one JSON record per run), outputs (CSV, JSON, OMPL benchmark logs), scores
and report (coverage, quality and agile scores as Markdown/HTML), slurm (job arrays), plots.
"""
