# A scene with an error on line 5 (unknown parent), for the `corvid scene check` ctest.
frames:
  - name: ball
    shape: sphere
    parent: shelf
    size: [0.05]
