# Semantic classes of an office (roam/SemanticMapping ~classes, ~traversable_classes).
# id: the label image's class id (0 is reserved for free space); colour: RGB for display.
classes:
  - {id: 1, name: floor, colour: [140, 120, 100]}
  - {id: 2, name: wall, colour: [175, 190, 215]}
  - {id: 3, name: ceiling, colour: [245, 235, 200]}
  - {id: 4, name: door, colour: [150, 80, 30]}
  - {id: 5, name: table, colour: [235, 160, 40]}
  - {id: 6, name: chair, colour: [40, 110, 225]}
  - {id: 7, name: cabinet, colour: [60, 170, 80]}
traversable_classes: [1]
