package crappy.dynamics;

/**
 * Test hook for the golden suite (docs/golden.md): the system property
 * {@code crappy.test.positionRate}, when set, replaces {@link ContactSolver#POSITION_RATE} in
 * every world built afterwards. It exists so a test can make a deliberate one-constant change to
 * the engine and show that the golden traces catch it at the first divergent update.
 *
 * <p>Read once per world, when its contact solver is constructed, never during an update, so
 * it costs the update loop nothing and a world never changes behaviour half way. Unset (always,
 * outside that test) the engine runs with its documented constant.
 */
final class PositionRateHook {
    static final String PROPERTY = "crappy.test.positionRate";

    private PositionRateHook() {
    }

    /** The position rate a new world uses. */
    static double value() {
        String text = System.getProperty(PROPERTY);
        if (text == null || text.isEmpty()) {
            return ContactSolver.POSITION_RATE;
        }
        double rate;
        try {
            rate = Double.parseDouble(text);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(PROPERTY + " must be a number in (0, 1] but was '" + text + "'");
        }
        if (!(rate > 0.0 && rate <= 1.0)) {
            throw new IllegalArgumentException(PROPERTY + " must be a number in (0, 1] but was " + text);
        }
        return rate;
    }
}
