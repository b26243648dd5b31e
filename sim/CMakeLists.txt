# DART-backed plant. DART is linked here and nowhere else.
