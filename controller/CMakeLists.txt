# controller/ targets
