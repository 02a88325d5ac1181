# Semantic classes of an outdoor village (roam/SemanticMapping ~classes, ~traversable_classes).
# id: the label image's class id (0 is reserved for free space); colour: RGB for display.
classes:
  - {id: 1, name: asphalt, colour: [80, 80, 85]}
  - {id: 2, name: dirt_road, colour: [160, 115, 70]}
  - {id: 3, name: grass, colour: [95, 180, 60]}
  - {id: 4, name: building, colour: [190, 60, 50]}
  - {id: 5, name: tree, colour: [20, 100, 35]}
  - {id: 6, name: car, colour: [30, 90, 210]}
  - {id: 7, name: street_light, colour: [250, 210, 40]}
  - {id: 8, name: fence, colour: [150, 95, 170]}
  - {id: 9, name: bleachers, colour: [0, 175, 175]}
traversable_classes: [1, 2, 3]
