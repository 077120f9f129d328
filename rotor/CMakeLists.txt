# rotor/ targets
