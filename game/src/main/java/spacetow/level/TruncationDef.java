package spacetow.level;

/**
 * How a connector limits its tension: {@code none} (plain Hooke's law), {@code zero}, {@code
 * standard} (clamp to ±limit), {@code tanh} (limit·tanh(x/limit)) or {@code partialTanh} (linear up
 * to safe·limit, tanh-shaped beyond, never past limit). {@code limit} and {@code safe} are NaN
 * where the rule does not use them.
 */
public record TruncationDef(String rule, double limit, double safe) {
    public static final TruncationDef NONE = new TruncationDef("none", Double.NaN, Double.NaN);
}
