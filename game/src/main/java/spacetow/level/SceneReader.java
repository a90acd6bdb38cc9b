package spacetow.level;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.geometry.Aabb;
import crappy.math.Rot;
import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.function.Consumer;
import spacetow.input.Echo;
import spacetow.input.FormatException;

/**
 * Turns a located JSON tree into a checked {@link SceneDef} or {@link LevelDef}
 * ({@code docs/scene-format.md}). Reads: the tree; writes: definitions whose every value has been
 * range-checked, so that building engine objects from them cannot fail. Any mistake becomes a
 * {@link FormatException} at the offending value: file, line, column, value and expectation.
 */
final class SceneReader {
    /** Above this the damping per update (rate × deltaT) would no longer be a small step at 50 updates/s. */
    static final double MAX_ANGULAR_DAMPING = 20.0;

    static final String SCENE_FORMAT = "crappy-scene";
    static final String LEVEL_FORMAT = "spacetow-level";
    static final int VERSION = 1;

    private static final Set<String> TRUNCATION_RULES = new LinkedHashSet<>(
            List.of("none", "zero", "standard", "tanh", "partial-tanh"));
    private static final Set<String> COLOUR_DIGITS = Set.of("0123456789abcdefABCDEF".split(""));

    /** The engine's defaults, so that a scene file means the same as the equivalent code. */
    /** Most contact passes a file may ask for; like the bound on sub-steps, more is a typo, not a setting. */
    static final int MAX_PASSES = 1000;
    static final double DEFAULT_FRICTION = 0.3;
    static final double DEFAULT_RESTITUTION = 0.5;

    private final String file;
    private final Consumer<OldSpelling> oldSpellings;

    /** A reader of {@code file} that tells {@code oldSpellings} of every value spelt as it used to be. */
    SceneReader(String file, Consumer<OldSpelling> oldSpellings) {
        this.file = file;
        this.oldSpellings = oldSpellings;
    }

    /** A plain scene; a level file is accepted too, and its game part ignored. */
    SceneDef scene(Node root) {
        Fields top = Fields.of(file, "", root);
        String format = header(top);
        SceneDef scene = sceneParts(top);
        if (format.equals(LEVEL_FORMAT)) {
            top.optional("game");
        }
        top.finish();
        return scene;
    }

    /** A level: the scene parts plus the required {@code game} object. */
    LevelDef level(String id, Node root) {
        Fields top = Fields.of(file, "", root);
        String format = header(top);
        if (!format.equals(LEVEL_FORMAT)) {
            throw top.fail("format", "format must be " + Echo.quote(LEVEL_FORMAT) + " for a level but was " + Echo.quote(format));
        }
        SceneDef scene = sceneParts(top);
        Fields game = top.object("game");
        top.finish();
        WallsDef walls = walls(game.object("walls"));
        Pose ship = pose(game.object("ship"));
        Pose payload = pose(game.object("payload"));
        Fields finish = game.object("finishLine");
        Vec2[] finishLine = ends(finish);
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
    private double angularDamping(Fields game) {
        if (!game.has("assist")) {
            return 0.0;
        }
        Fields f = game.object("assist");
        double rate = f.number("angularDamping", 0.0, Fields.Bound.nonNegative());
        if (rate * 0.0 != 0.0 || rate > MAX_ANGULAR_DAMPING) {
            throw f.fail("angularDamping", f.pathOf("angularDamping") + " must be from 0 to " + MAX_ANGULAR_DAMPING
                    + " per second but was " + rate);
        }
        f.finish();
        return rate;
    }

    private String header(Fields top) {
        String format = top.string("format");
        if (!format.equals(SCENE_FORMAT) && !format.equals(LEVEL_FORMAT)) {
            throw top.fail("format", "format must be " + Echo.quote(SCENE_FORMAT) + " or " + Echo.quote(LEVEL_FORMAT) + " but was "
                    + Echo.quote(format));
        }
        int version = top.integer("version", Integer.MIN_VALUE, Integer.MAX_VALUE);
        if (version != VERSION) {
            throw top.fail("version", "version must be " + VERSION + " but was " + version);
        }
        top.string("description", "");
        return format;
    }

    private SceneDef sceneParts(Fields top) {
        String name = top.string("name");
        WorldDef world = top.has("world") ? world(top.object("world")) : WorldDef.DEFAULT;
        Map<String, BodyDef> byName = new LinkedHashMap<>();
        // read once, so each body's tree goes as soon as its definition is made
        List<BodyDef> bodies = top.listOnce("bodies", false, e -> body(e.object(), byName));
        List<ConnectorDef> connectors = top.list("connectors", false, e -> connector(e.object(), byName));
        JointReader joints = new JointReader((f, field) -> bodyRef(f, field, byName));
        List<JointDef> jointDefs = top.list("joints", false, e -> joints.joint(e.object(), byName));
        Optional<AccuracyDef> accuracy = top.has("accuracy") ? Optional.of(accuracy(top.object("accuracy")))
                : Optional.empty();
        return new SceneDef(name, world, bodies, connectors, jointDefs, accuracy);
    }

    /** The accuracy the scene needs: at least one of the two bounds, each a positive number. */
    private AccuracyDef accuracy(Fields f) {
        double position = f.number("position", Double.POSITIVE_INFINITY, Fields.Bound.positive());
        double energy = f.number("energy", Double.POSITIVE_INFINITY, Fields.Bound.positive());
        f.finish();
        if (!f.has("position") && !f.has("energy")) {
            throw f.fail(f.path() + " must state position, energy or both but was empty");
        }
        return new AccuracyDef(position, energy);
    }

    private WorldDef world(Fields f) {
        WorldDef world = new WorldDef(
                f.vec("gravity", WorldDef.DEFAULT_GRAVITY),
                f.number("deltaT", WorldDef.DEFAULT_DELTA_T, Fields.Bound.between(1e-6, 1.0, "from 0.000001 to 1")),
                f.integer("iterations", WorldDef.DEFAULT_ITERATIONS, 1, 100_000),
                f.integer("substeps", WorldDef.DEFAULT_SUBSTEPS, 1, 1000),
                f.string("integrator", null),
                f.has("contacts") ? contacts(f.object("contacts")) : ContactSettings.DEFAULT,
                f.has("sleep") ? sleep(f.object("sleep")) : SleepSettings.OFF);
        if (world.integrator() != null) {
            Integrator integrator = EngineDefs.integrator(world.integrator());
            if (integrator == null) {
                throw f.fail("integrator", f.pathOf("integrator") + " must be one of " + EngineDefs.integratorNames()
                        + " but was " + Echo.quote(world.integrator()));
            }
            noteOldSpelling(f, "integrator", integrator);
        }
        f.finish();
        return world;
    }

    /** The world's contact settings; each absent field takes its value from {@link ContactSettings#DEFAULT}. */
    private ContactSettings contacts(Fields f) {
        int velocityPasses = f.integer("velocityPasses", ContactSettings.DEFAULT_VELOCITY_PASSES, 1, MAX_PASSES);
        int positionPasses = f.integer("positionPasses", ContactSettings.DEFAULT_POSITION_PASSES, 0, MAX_PASSES);
        String timingName = f.string("impulseTiming", EngineDefs.timingName(ContactSettings.DEFAULT.timing()));
        ImpulseTiming timing = EngineDefs.timing(timingName);
        if (timing == null) {
            throw f.fail("impulseTiming", f.pathOf("impulseTiming") + " must be one of " + EngineDefs.timingNames()
                    + " but was " + Echo.quote(timingName));
        }
        if (f.has("impulseTiming")) {
            noteOldSpelling(f, "impulseTiming", timing);
        }
        f.finish();
        return new ContactSettings(velocityPasses, positionPasses, timing);
    }

    /**
     * The world's sleep settings. Giving the object asks for sleeping, so {@code enabled} defaults
     * to true here (an absent object is {@link SleepSettings#OFF}); each absent tolerance takes the
     * engine default. The bounds are the engine's ({@link SleepSettings}).
     */
    private SleepSettings sleep(Fields f) {
        boolean enabled = f.bool("enabled", true);
        double linear = f.number("linearTolerance", SleepSettings.DEFAULT_LINEAR_TOLERANCE, Fields.Bound.nonNegative());
        double angular = f.number("angularTolerance", SleepSettings.DEFAULT_ANGULAR_TOLERANCE, Fields.Bound.nonNegative());
        double time = f.number("timeToSleep", SleepSettings.DEFAULT_TIME_TO_SLEEP, Fields.Bound.positive());
        f.finish();
        return new SleepSettings(enabled, linear, angular, time);
    }

    /** One body; a named body is also entered in {@code byName}, whose names must be unique. */
    private BodyDef body(Fields f, Map<String, BodyDef> byName) {
        String name = f.string("name", null);
        if (name != null && byName.containsKey(name)) {
            throw f.fail("name", f.pathOf("name") + " " + Echo.quote(name) + " is used by an earlier body, expected unique names");
        }
        BodyKind type = bodyKind(f);
        Vec2 position = f.vec("position", Vec2.ZERO);
        double angle = f.number("angle", 0.0);
        Vec2 velocity = f.vec("velocity", Vec2.ZERO);
        double angularVelocity = f.number("angularVelocity", 0.0);
        ShapeDef shape = shape(f.object("shape"), false).get(0);
        double density = f.number("density", 1.0, Fields.Bound.nonNegative());
        // Moving bodies divide by their mass and inertia, so they need an area and a positive density.
        boolean moving = type != BodyKind.STATIC;
        String typeName = type.fileName();
        if (moving && !(shape instanceof ShapeDef.Circle || shape instanceof ShapeDef.Polygon)) {
            throw f.fail("shape", f.pathOf("shape") + " of a " + typeName + " body must have an area"
                    + " (circle, polygon or box) but was " + shape.kind());
        }
        if (moving && density <= 0.0) {
            throw f.fail("density", f.pathOf("density") + " of a " + typeName + " body must be > 0 but was "
                    + f.required("density").text);
        }
        if (moving) {
            DerivedQuantities.check(f, shape, density, velocity, angularVelocity);
        }
        double friction = f.number("friction", DEFAULT_FRICTION, Fields.Bound.nonNegative());
        double restitution = f.number("restitution", DEFAULT_RESTITUTION, Fields.Bound.between(0.0, 1.0, "from 0 to 1"));
        int tags = f.integer("tags", 0, Integer.MIN_VALUE, Integer.MAX_VALUE);
        int canCollideWith = f.integer("canCollideWith", -1, Integer.MIN_VALUE, Integer.MAX_VALUE);
        boolean intangible = f.bool("intangible", false);
        boolean frozenPosition = f.bool("frozenPosition", false);
        boolean frozenRotation = f.bool("frozenRotation", false);
        double mass = f.number("mass", Double.NaN, Fields.Bound.positive());
        double inertia = f.number("inertia", Double.NaN, Fields.Bound.positive());
        if (!moving && (!Double.isNaN(mass) || !Double.isNaN(inertia))) {
            throw f.fail(Double.isNaN(mass) ? "inertia" : "mass", f.path() + " is static, so it cannot have a mass or inertia");
        }
        ScriptDef script = null;
        if (f.has("script")) {
            if (type != BodyKind.KINEMATIC) {
                throw f.fail("script", f.pathOf("script") + " is only for kinematic bodies but " + f.path() + " is " + typeName);
            }
            script = ScriptReader.script(f.object("script"));
        }
        if (type == BodyKind.STATIC && (velocity.x() != 0.0 || velocity.y() != 0.0 || angularVelocity != 0.0)) {
            throw f.fail(velocity.x() != 0.0 || velocity.y() != 0.0 ? "velocity" : "angularVelocity",
                    f.path() + " is static, so it cannot have a velocity or angularVelocity");
        }
        BodyDef body = new BodyDef(name, type, position, angle, velocity, angularVelocity, shape, density, friction,
                restitution, tags, canCollideWith, intangible, frozenPosition, frozenRotation, mass, inertia, script);
        f.finish();
        if (name != null) {
            byName.put(name, body);
        }
        return body;
    }

    private BodyKind bodyKind(Fields f) {
        String type = f.string("type");
        for (BodyKind kind : BodyKind.values()) {
            if (kind.fileName().equals(type)) {
                return kind;
            }
        }
        throw f.fail("type", f.pathOf("type") + " must be one of static, dynamic, kinematic but was " + Echo.quote(type));
    }

    /**
     * One shape, or for a {@code chain} (allowed in walls only) the edges it stands for. Reads
     * {@code kind} first so that the fields expected in the message are the ones of that kind.
     */
    List<ShapeDef> shape(Fields f, boolean allowChain) {
        String kind = f.string("kind");
        List<ShapeDef> shapes = new ArrayList<>();
        switch (kind) {
            case "circle" -> shapes.add(new ShapeDef.Circle(f.vec("center", Vec2.ZERO),
                    f.number("radius", Fields.Bound.positive())));
            case "edge" -> {
                Vec2[] ends = ends(f);
                shapes.add(new ShapeDef.Edge(ends[0], ends[1], f.number("depth", 0.0, Fields.Bound.nonNegative())));
            }
            case "line" -> {
                Vec2[] ends = ends(f);
                shapes.add(new ShapeDef.Line(ends[0], ends[1]));
            }
            case "polygon" -> shapes.add(polygon(f, f.list("vertices", true, Fields.Element::vec)));
            case "box" -> shapes.add(box(f));
            case "chain" -> {
                if (!allowChain) {
                    throw f.fail("kind", f.pathOf("kind") + " 'chain' is only allowed in game.walls.shapes,"
                            + " expected circle, edge, line, polygon or box");
                }
                shapes.addAll(chain(f));
            }
            default -> throw f.fail("kind", f.pathOf("kind") + " must be one of circle, edge, line, polygon, box"
                    + (allowChain ? ", chain" : "") + " but was " + Echo.quote(kind));
        }
        f.finish();
        return shapes;
    }

    private Vec2[] ends(Fields f) {
        Vec2 start = f.vec("start");
        Vec2 end = f.vec("end");
        if (start.distance(end) <= 1e-9) {
            throw f.fail("end", f.pathOf("end") + " must differ from start " + show(start)
                    + ", expected a segment of non-zero length");
        }
        return new Vec2[] {start, end};
    }

    private ShapeDef.Polygon polygon(Fields f, List<Vec2> vertices) {
        String problem = PolygonCheck.problem(vertices);
        if (problem != null) {
            throw f.fail("vertices", f.pathOf("vertices") + " " + problem);
        }
        return new ShapeDef.Polygon(vertices);
    }

    private ShapeDef.Polygon box(Fields f) {
        double hw = f.number("halfWidth", Fields.Bound.positive());
        double hh = f.number("halfHeight", Fields.Bound.positive());
        Vec2 center = f.vec("center", Vec2.ZERO);
        Rot rot = Rot.of(f.number("angle", 0.0));
        List<Vec2> corners = new ArrayList<>();
        for (Vec2 c : List.of(new Vec2(-hw, -hh), new Vec2(hw, -hh), new Vec2(hw, hh), new Vec2(-hw, hh))) {
            corners.add(rot.apply(c).plus(center));
        }
        // Far from the origin a small box's corners round to the same doubles: say so here, where
        // the file can be pointed at, rather than let the engine refuse the polygon.
        String problem = PolygonCheck.problem(corners);
        if (problem != null) {
            throw f.fail("halfWidth", f.pathOf("halfWidth") + " " + hw + " and halfHeight " + hh + " at center "
                    + show(center) + " give a box that " + problem + " in double precision, expected a box whose"
                    + " corners stay distinct");
        }
        return new ShapeDef.Polygon(corners);
    }

    /** A polyline of one-way edges; each edge faces left of its direction, so go anticlockwise round a cave. */
    private List<ShapeDef> chain(Fields f) {
        List<Vec2> points = f.list("points", true, Fields.Element::vec);
        boolean closed = f.bool("closed", false);
        double depth = f.number("depth", 0.0, Fields.Bound.nonNegative());
        if (points.size() < 2) {
            throw f.fail("points", f.pathOf("points") + " has " + points.size() + " points, needs at least 2");
        }
        List<ShapeDef> edges = new ArrayList<>();
        int count = closed ? points.size() : points.size() - 1;
        for (int i = 0; i < count; i++) {
            Vec2 a = points.get(i);
            Vec2 b = points.get((i + 1) % points.size());
            if (a.distance(b) <= 1e-9) {
                throw f.fail("points", f.pathOf("points") + " has coincident points " + i + " and "
                        + ((i + 1) % points.size()) + ", expected each edge to have non-zero length");
            }
            edges.add(new ShapeDef.Edge(a, b, depth));
        }
        return edges;
    }

    private ConnectorDef connector(Fields f, Map<String, BodyDef> byName) {
        String a = bodyRef(f, "bodyA", byName);
        String b = bodyRef(f, "bodyB", byName);
        if (a.equals(b)) {
            throw f.fail("bodyB", f.pathOf("bodyB") + " must differ from bodyA but both are " + Echo.quote(a));
        }
        ConnectorDef connector = new ConnectorDef(a, f.vec("anchorA", Vec2.ZERO), b, f.vec("anchorB", Vec2.ZERO),
                f.number("naturalLength", Double.NaN, Fields.Bound.nonNegative()),
                f.number("stiffness", Fields.Bound.nonNegative()),
                f.number("damping", 0.0, Fields.Bound.nonNegative()),
                f.has("truncation") ? truncation(f.object("truncation")) : TruncationDef.NONE,
                f.bool("collide", true));
        f.finish();
        return connector;
    }

    private String bodyRef(Fields f, String field, Map<String, BodyDef> byName) {
        String name = f.string(field);
        if (!byName.containsKey(name)) {
            List<String> names = new ArrayList<>();
            for (String n : byName.keySet()) {
                names.add("" + Echo.quote(n));
            }
            throw f.fail(field, f.pathOf(field) + " names no body: " + Echo.quote(name) + ", expected one of "
                    + (names.isEmpty() ? "(no named bodies)" : String.join(", ", names)));
        }
        return name;
    }

    private TruncationDef truncation(Fields f) {
        // Read case-insensitively; the earlier spelling partialTanh is still accepted.
        String given = f.string("rule");
        String rule = given.trim().toLowerCase(Locale.ROOT).equals("partialtanh") ? "partial-tanh"
                : given.trim().toLowerCase(Locale.ROOT);
        if (!TRUNCATION_RULES.contains(rule)) {
            throw f.fail("rule", f.pathOf("rule") + " must be one of " + String.join(", ", TRUNCATION_RULES)
                    + " but was " + Echo.quote(given));
        }
        if (!given.trim().toLowerCase(Locale.ROOT).equals(rule)) {
            oldSpellings.accept(f.oldSpelling("rule", rule));
        }
        boolean limited = rule.equals("standard") || rule.equals("tanh") || rule.equals("partial-tanh");
        double limit = limited ? f.number("limit", Fields.Bound.positive()) : Double.NaN;
        double safe = rule.equals("partial-tanh")
                ? f.number("safe", new Fields.Bound("> 0 and < 1", x -> x > 0.0 && x < 1.0)) : Double.NaN;
        f.finish();
        return new TruncationDef(rule, limit, safe);
    }

    /** Tells of a value named in a spelling other than its kebab-case one (case aside, which is free). */
    private void noteOldSpelling(Fields f, String field, Enum<?> value) {
        String given = f.string(field, null);
        if (EnumNames.isOldSpelling(value, given)) {
            oldSpellings.accept(f.oldSpelling(field, EnumNames.kebab(value)));
        }
    }

    private Pose pose(Fields f) {
        Pose pose = new Pose(f.vec("position"), f.number("angle", 0.0));
        f.finish();
        return pose;
    }

    private WallsDef walls(Fields f) {
        double friction = f.number("friction", 0.3, Fields.Bound.nonNegative());
        double restitution = f.number("restitution", 0.0, Fields.Bound.between(0.0, 1.0, "from 0 to 1"));
        List<ShapeDef> shapes = new ArrayList<>();
        f.list("shapes", true, e -> shapes.addAll(shape(e.object(), true)));
        if (shapes.isEmpty()) {
            throw f.fail("shapes", f.pathOf("shapes") + " is empty, expected at least one wall shape");
        }
        f.finish();
        return new WallsDef(friction, restitution, shapes);
    }

    private BackgroundDef background(Fields game) {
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

    private String colour(Fields f, String field, String fallback) {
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

    private List<InterludeDef> interludes(Fields game) {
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
                throw region.fail("max", region.pathOf("max") + " must be above and right of min " + show(min)
                        + " but was " + show(max));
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

    private static String show(Vec2 v) {
        return "[" + v.x() + ", " + v.y() + "]";
    }
}
