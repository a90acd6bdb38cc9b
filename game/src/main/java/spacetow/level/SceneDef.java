package spacetow.level;

import java.util.List;

/** A plain engine scene: world configuration, bodies and connectors, no game rules. */
public record SceneDef(String name, WorldDef world, List<BodyDef> bodies, List<ConnectorDef> connectors) {
    public SceneDef {
        bodies = List.copyOf(bodies);
        connectors = List.copyOf(connectors);
    }
}
