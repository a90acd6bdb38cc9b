package spacetow.level;

import crappy.geometry.Aabb;
import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import spacetow.input.Echo;

/**
 * Reads the {@code game} object of a level file ({@code docs/level-design.md}): the cave walls, the
 * ship's and payload's starting poses, the finish line, the background, the interludes, the
 * flight assist and the debris rules.
 */
final class GameReader {
    /** Above this the damping per update (rate × deltaT) would no longer be a small step at 50 updates/s. */
    static final double MAX_ANGULAR_DAMPING = 20.0;

    private static final Set<String> COLOUR_DIGITS = Set.of("0123456789abcdefABCDEF".split(""));

    private GameReader() {
    }

    /** Level {@code id} of {@code scene} with the rules of {@code game}. */
    static LevelDef level(String id, SceneDef scene, Fields game) {
        WallsDef walls = walls(game.object("walls"));
        Pose ship = pose(game.object("ship"));
        Pose payload = pose(game.object("payload"));
        Fields finish = game.object("finishLine");
        Vec2[] finishLine = ShapeReader.ends(finish);
        finish.finish();
        BackgroundDef background = background(game);
        List<InterludeDef> interludes = interludes(game);
        double angularDamping = angularDamping(game);
        DebrisDef debris = DebrisDef.read(game);
        game.finish();
        return new LevelDef(id, scene.name(), scene, walls, ship, payload, finishLine[0], finishLine[1],
                background, interludes, angularDamping, debris);
    }

    /** The optional flight assist {@code "assist": {"angularDamping": rate}}; 0 (none) when absent. */
    private static double angularDamping(Fields game) {
        if (!game.has("assist")) {
            return 0.0;
        }
        Fields f = game.object("assist");
        double rate = f.number("angularDamping", 0.0, Bound.nonNegative());
        if (rate * 0.0 != 0.0 || rate > MAX_ANGULAR_DAMPING) {
            throw f.fail("angularDamping", f.pathOf("angularDamping") + " must be from 0 to " + MAX_ANGULAR_DAMPING
                    + " per second but was " + rate);
        }
        f.finish();
        return rate;
    }

    private static Pose pose(Fields f) {
        Pose pose = new Pose(f.vec("position"), f.number("angle", 0.0));
        f.finish();
        return pose;
    }

    private static WallsDef walls(Fields f) {
        double friction = f.number("friction", 0.3, Bound.nonNegative());
        double restitution = f.number("restitution", 0.0, Bound.unit());
        List<ShapeDef> shapes = new ArrayList<>();
        f.list("shapes", true, e -> shapes.addAll(ShapeReader.shape(e.object(), true)));
        if (shapes.isEmpty()) {
            throw f.fail("shapes", f.pathOf("shapes") + " is empty, expected at least one wall shape");
        }
        f.finish();
        return new WallsDef(friction, restitution, shapes);
    }

    private static BackgroundDef background(Fields game) {
        if (!game.has("background")) {
            return BackgroundDef.DEFAULT;
        }
        Fields f = game.object("background");
        BackgroundDef background = new BackgroundDef(colour(f, "top", BackgroundDef.DEFAULT.top()),
                colour(f, "bottom", BackgroundDef.DEFAULT.bottom()),
                f.integer("stars", BackgroundDef.DEFAULT.stars(), 0, 100_000),
                f.integer("starSeed", (int) BackgroundDef.DEFAULT.starSeed(), Integer.MIN_VALUE, Integer.MAX_VALUE));
        f.finish();
        return background;
    }

    private static String colour(Fields f, String field, String fallback) {
        String value = f.string(field, fallback);
        boolean ok = value.length() == 7 && value.charAt(0) == '#';
        for (int i = 1; ok && i < 7; i++) {
            ok = COLOUR_DIGITS.contains(value.substring(i, i + 1));
        }
        if (!ok) {
            throw f.fail(field, f.pathOf(field) + " must be a colour '#rrggbb' but was " + Echo.quote(value));
        }
        return value;
    }

    private static List<InterludeDef> interludes(Fields game) {
        Set<String> ids = new LinkedHashSet<>();
        return game.list("interludes", false, e -> {
            Fields f = e.object();
            String id = f.string("id");
            if (!ids.add(id)) {
                throw f.fail("id", f.pathOf("id") + " " + Echo.quote(id) + " is used by an earlier interlude, expected unique ids");
            }
            Fields region = f.object("region");
            Vec2 min = region.vec("min");
            Vec2 max = region.vec("max");
            if (!(min.x() < max.x() && min.y() < max.y())) {
                throw region.fail("max", region.pathOf("max") + " must be above and right of min "
                        + ShapeReader.show(min) + " but was " + ShapeReader.show(max));
            }
            region.finish();
            List<String> lines = f.list("lines", true, Fields.Element::string);
            if (lines.isEmpty()) {
                throw f.fail("lines", f.pathOf("lines") + " is empty, expected at least one line of text");
            }
            f.finish();
            return new InterludeDef(id, new Aabb(min.x(), min.y(), max.x(), max.y()), lines);
        });
    }
}
