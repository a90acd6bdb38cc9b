package crappy.dynamics;

/** One joint's changeable values at a moment: its accumulated impulses ({@link Joint#impulses()}). */
public record JointState(Joint joint, double[] impulses) {
    public JointState {
        impulses = impulses.clone();
    }

    @Override
    public double[] impulses() {
        return impulses.clone();
    }
}
