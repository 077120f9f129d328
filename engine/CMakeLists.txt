# engine/ targets
