# The project's commands; each sets up .venv (pinned) first when it is missing.
.PHONY: run test bench stress venv clean

venv:
	@scripts/bootstrap

run: venv
	@.venv/bin/robot-kinematics demo

test: venv
	@.venv/bin/python -m pytest

bench: venv
	@.venv/bin/python bench/run_all.py
	@.venv/bin/python bench/bench_ros.py
	@.venv/bin/python bench/bench_live.py

stress: venv
	@.venv/bin/python bench/stress_nodes.py

clean:
	rm -rf .venv build install log
