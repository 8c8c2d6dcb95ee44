task: {start: {x: 0, y: 0}, goal: [1, 0]}
