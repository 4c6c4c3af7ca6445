# Placeholder until the viewer lands (issue 3): no target yet.
