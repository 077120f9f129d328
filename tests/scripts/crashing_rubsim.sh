#!/bin/sh
# A stand-in for rubsim that crashes on every input: scripts_fuzz_detects_a_crash runs
# scripts/fuzz_scenarios.py on it and must fail.
kill -SEGV $$
