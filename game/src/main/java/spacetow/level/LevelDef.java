package spacetow.level;

import crappy.math.Vec2;
import java.util.List;

/**
 * A SpaceTow level: a plain scene (world configuration and any extra bodies and connectors) plus
 * the game's parts: cave walls, ship and payload start poses, the invisible finish line, the
 * background, interlude texts and how much crash debris it keeps. Game rules (layers, tow rope, crash and win) are code, not data.
 *
 * @param id the level's file name without {@code .json}
 * @param shipAngularDamping the optional flight assist (1/s, 0 = none, the default): the game damps
 *     the ship's rotation by this rate, so it stops turning soon after the keys are released
 */
public record LevelDef(String id, String title, SceneDef scene, WallsDef walls, Pose ship, Pose payload,
        Vec2 finishStart, Vec2 finishEnd, BackgroundDef background, List<InterludeDef> interludes,
        double shipAngularDamping, DebrisDef debris) {
    public LevelDef {
        interludes = List.copyOf(interludes);
    }

    /** This level with its scene simulated at {@code world} (e.g. {@code world().withPreset(p)}); everything else kept. */
    public LevelDef withWorld(WorldDef world) {
        SceneDef s = scene;
        return new LevelDef(id, title, new SceneDef(s.name(), world, s.bodies(), s.connectors(), s.joints()), walls, ship, payload,
                finishStart, finishEnd, background, interludes, shipAngularDamping, debris);
    }

    /** This level keeping {@code debris} instead of its own debris bound; everything else kept. */
    public LevelDef withDebris(DebrisDef debris) {
        return new LevelDef(id, title, scene, walls, ship, payload, finishStart, finishEnd, background, interludes,
                shipAngularDamping, debris);
    }
}
