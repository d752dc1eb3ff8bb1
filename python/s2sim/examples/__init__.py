"""Example agents: small, dependency-free policies that show the API and test the server."""
