robot: &a [*a]
