# io: see the folder's files
