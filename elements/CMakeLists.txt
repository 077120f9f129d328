# elements/ targets
