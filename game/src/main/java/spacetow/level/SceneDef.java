package spacetow.level;

import java.util.List;
import java.util.Optional;

/**
 * A plain engine scene: world configuration, bodies, connectors and joints, no game rules, and the
 * accuracy its run needs if the file states one.
 */
public record SceneDef(String name, WorldDef world, List<BodyDef> bodies, List<ConnectorDef> connectors,
        List<JointDef> joints, Optional<AccuracyDef> accuracy) {
    public SceneDef {
        bodies = List.copyOf(bodies);
        connectors = List.copyOf(connectors);
        joints = List.copyOf(joints);
    }

    /** A scene that states no accuracy. */
    public SceneDef(String name, WorldDef world, List<BodyDef> bodies, List<ConnectorDef> connectors,
            List<JointDef> joints) {
        this(name, world, bodies, connectors, joints, Optional.empty());
    }
}
