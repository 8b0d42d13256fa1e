obstacles:
  - {name: rock, mesh: no_such_rock.stl}
