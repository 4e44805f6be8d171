# OpenColorIO-style manifold transforms and bakers arrive with the colour-manifold transform issue.
