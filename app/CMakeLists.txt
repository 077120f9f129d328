# app/ targets
