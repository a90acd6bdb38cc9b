package spacetow.level;

import crappy.math.Vec2;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.function.Consumer;
import spacetow.input.Echo;

/**
 * Reads a scene file's {@code connectors} ({@code docs/scene-format.md#connector}): springs between
 * two named bodies, with their tension truncation, and resolves body names for connectors and joints.
 */
final class ConnectorReader {
    private static final Set<String> TRUNCATION_RULES = new LinkedHashSet<>(
            List.of("none", "zero", "standard", "tanh", "partial-tanh"));

    private final Map<String, BodyDef> byName;
    private final Consumer<OldSpelling> oldSpellings;

    /** A reader of connectors between the bodies of {@code byName}, telling {@code oldSpellings} of older spellings. */
    ConnectorReader(Map<String, BodyDef> byName, Consumer<OldSpelling> oldSpellings) {
        this.byName = byName;
        this.oldSpellings = oldSpellings;
    }

    ConnectorDef connector(Fields f) {
        String a = bodyRef(f, "bodyA");
        String b = bodyRef(f, "bodyB");
        if (a.equals(b)) {
            throw f.fail("bodyB", f.pathOf("bodyB") + " must differ from bodyA but both are " + Echo.quote(a));
        }
        ConnectorDef connector = new ConnectorDef(a, f.vec("anchorA", Vec2.ZERO), b, f.vec("anchorB", Vec2.ZERO),
                f.number("naturalLength", Double.NaN, Bound.nonNegative()),
                f.number("stiffness", Bound.nonNegative()),
                f.number("damping", 0.0, Bound.nonNegative()),
                f.has("truncation") ? truncation(f.object("truncation")) : TruncationDef.NONE,
                f.bool("collide", true));
        f.finish();
        return connector;
    }

    /** The body named by {@code field}, which must be one of the named bodies (the message lists them). */
    String bodyRef(Fields f, String field) {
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
        double limit = limited ? f.number("limit", Bound.positive()) : Double.NaN;
        double safe = rule.equals("partial-tanh")
                ? f.number("safe", new Bound("> 0 and < 1", x -> x > 0.0 && x < 1.0)) : Double.NaN;
        f.finish();
        return new TruncationDef(rule, limit, safe);
    }
}
