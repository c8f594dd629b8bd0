"""Map-aided particle filters: on the navigation graph (thesis §V.3) and, as a
baseline, on the walkable surface (§V.2.4).  Vectorised over particles."""
