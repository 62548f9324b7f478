radars: []
