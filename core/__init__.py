"""PedNav core: the algorithms, pure Python (numpy, scipy, shapely, networkx,
scikit-learn, pyproj). Nothing under this package imports ``qgis``."""
