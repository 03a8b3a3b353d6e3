// A cell that over-packs far beyond close pack gets a contact correction
// that throws its parcels out at absurd speeds: the run then re-mixes the
// bed, or stops later with a floating point exception, or its tracking
// hangs on parcels crossing millions of cells in a step (doc/bam-model.md
// section 7, validation/blowUps).  Stop at the first such step, with its
// numbers, instead.
{
    scalar speed2 = 0;
    label celli = -1;
    for (const auto& p : kinematicCloud)
    {
        if (magSqr(p.U()) > speed2)
        {
            speed2 = magSqr(p.U());
            celli = p.cell();
        }
    }
    const scalar speed = returnReduce(Foam::sqrt(speed2), maxOp<scalar>());

    if (speed > maxParcelSpeed)
    {
        // The volume fraction where it happened, from the processor that
        // holds the fastest parcel
        const volScalarField theta(kinematicCloud.theta());
        scalar thetaAt =
            (celli >= 0 && Foam::sqrt(speed2) == speed)
          ? theta[celli] : -1;
        reduce(thetaAt, maxOp<scalar>());

        FatalErrorInFunction
            << "cloud " << kinematicCloud.name() << " blew up at t = "
            << runTime.timeName() << " s: a parcel moves at " << speed
            << " m/s, above maxParcelSpeed = " << maxParcelSpeed
            << " m/s (solution dictionary of constant/"
            << kinematicCloud.name() << "Properties, range "
            << maxParcelSpeedRange << ", default " << maxParcelSpeedDefault
            << "); its cell holds particle volume fraction "
            << thetaAt << ", the cloud's maximum "
            << gMax(theta.primitiveField())
            << ".  The usual cause: a cell over-packed and the contact"
            << " stress threw its parcels out; the run is stopped rather"
            << " than tracked on.  packingModel boundedImplicit bounds the"
            << " correction (doc/bam-model.md section 7)."
            << exit(FatalError);
    }
}
