"""Recipes of the bundled worlds: the thesis's ten environments (Table 6.1 free areas and
§6.1.1 complexity classes), ``small`` for fast tests and ``default`` for the main job.

Regenerate with ``rosrun world_generator generate --bundled all``; the result is
byte-for-byte reproducible (fixed seeds, fixed parameters).
"""
from collections import OrderedDict

from .building_layout import BuildingParams

# name -> (target free area m^2, seed, parameters, description)
RECIPES = OrderedDict([
    ("small", (200.0, 11, BuildingParams("low", "straight", room_width=(5.5, 8.0), room_depth=(4.5, 5.5),
                                         extra_door_prob=0.0), "fast tests: one corridor, rooms both sides")),
    ("default", (750.0, 21, BuildingParams("medium", "L", rows=(2, 1)),
                 "main job: L corridor, rooms behind rooms on one side")),
    ("env01", (1420.0, 101, BuildingParams("low", "straight", room_depth=(5.0, 7.5)),
               "low: one straight corridor, rooms on both sides")),
    ("env02", (1000.0, 102, BuildingParams("low", "L"), "low: one L-shaped corridor, rooms on both sides")),
    ("env03", (3410.0, 103, BuildingParams("medium", "loop", rows=(1, 2), center="courtyard"),
               "medium: corridor loop round a courtyard, rooms behind rooms inside")),
    ("env04", (1270.0, 104, BuildingParams("medium", "straight", rows=(2, 1)),
               "medium: straight corridor, rooms behind rooms on one side")),
    ("env05", (1740.0, 105, BuildingParams("medium", "L", rows=(2, 2)),
               "medium: L corridor, rooms behind rooms on both sides")),
    ("env06", (2820.0, 106, BuildingParams("medium", "T", rows=(2, 2)),
               "medium: T corridors, rooms behind rooms")),
    ("env07", (3180.0, 107, BuildingParams("high", "loop", rows=(1, 2), center="hall", halls=3, nonconvex=4),
               "high: corridor loop round a central hall, halls and L-shaped rooms")),
    ("env08", (2150.0, 108, BuildingParams("high", "T", rows=(2, 1), halls=3, nonconvex=4, chamfers=2),
               "high: T corridors, halls, non-convex rooms, two chamfered corners")),
    ("env09", (1940.0, 109, BuildingParams("high", "L", rows=(2, 1), halls=2, nonconvex=3, rotation_deg=25.0),
               "high: L corridor, halls, non-convex rooms, building rotated by 25 degrees")),
    ("env10", (1800.0, 110, BuildingParams("high", "straight", rows=(2, 2), halls=2, nonconvex=3,
                                           oblique_prob=0.35, chamfers=2),
               "high: straight corridor, halls, oblique room walls and chamfered corners")),
])

ENVIRONMENTS = ["env%02d" % i for i in range(1, 11)]
