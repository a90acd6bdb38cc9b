package spacetow.golden;

import spacetow.input.Echo;

/**
 * Where a branched golden starts: the golden it continues and the update of that golden's run it
 * continues from (as {@code spacetow record --from-trace golden/PARENT.mcap --at AT}). The branch
 * runs with its parent's level, configuration and seed; only its inputs are its own.
 *
 * @param parent the parent golden's name ("level1-complete")
 * @param at the parent's update the branch continues from, 1 or more
 */
public record GoldenBranch(String parent, long at) {
    public GoldenBranch {
        if (!parent.matches("[A-Za-z0-9][A-Za-z0-9_.-]*")) {
            throw new IllegalArgumentException("branch.parent must be a golden's name (as golden/NAME.mcap) but was "
                    + Echo.quote(parent));
        }
        if (at < 1) {
            throw new IllegalArgumentException("branch.at must be an update >= 1 but was " + at);
        }
    }
}
