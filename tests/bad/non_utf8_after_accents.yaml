objects: []  # café crème �
