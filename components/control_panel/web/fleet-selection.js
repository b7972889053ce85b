// The robot the fleet view is filtered to: one click on a robot (its marker on the arena or its
// row in #fleet-robots) selects it, a click on it again or on #task-filter-all clears it. The
// parts that draw it read selectedRobot(); a change asks for a frame at once.

let selected = '';
let redraw = () => {};

export function selectedRobot() {
  return selected;
}

// name: the robot clicked; the same robot again, or '', clears the filter.
export function toggleRobot(name) {
  selected = !name || name === selected ? '' : String(name);
  redraw();
}

export function onSelectionChange(callback) {
  redraw = callback;
}
