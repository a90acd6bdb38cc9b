package spacetow.level;

import java.util.List;

/**
 * A level's static cave geometry: shapes in world coordinates, each becoming one static body on
 * the walls layer, with one material for all of them.
 */
public record WallsDef(double friction, double restitution, List<ShapeDef> shapes) {
    public WallsDef {
        shapes = List.copyOf(shapes);
    }
}
