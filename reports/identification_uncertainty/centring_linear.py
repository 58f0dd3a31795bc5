#!/usr/bin/python3
# The centring of the cluster meat over logs in a linear model (README.md, "Several
# recordings"): an intercept-and-slope line fitted jointly to groups of samples, with a
# Gaussian prior on the intercept whose mean is off the truth; the median 95 % half-width of
# the intercept over 400 replicates, t sigma_logs (with the prior's part at the normal
# quantile, as identify makes it) for the totals centred on their mean ('mean') and on each
# group's information share ('info', what identify does), and the HAC one ('hac').
#
#   /usr/bin/python3 reports/identification_uncertainty/centring_linear.py
import numpy as np
from scipy import stats
rng=np.random.default_rng(1)
def run(sizes, prior_sigma, prior_off, reps=2000, offs=0.0):
    t=stats.t.ppf(0.975,len(sizes)-1)
    res={'mean':[], 'info':[], 'hac':[]}
    cov={'mean':0,'info':0,'hac':0}
    for r in range(reps):
        x=[];y=[];g=[]
        for c,n in enumerate(sizes):
            xc=np.column_stack([np.ones(n), rng.normal(size=n)])
            u=offs*rng.normal()
            yc=1.0+0.5*xc[:,1]+u+rng.normal(size=n)
            x.append(xc); y.append(yc)
        X=np.vstack(x); Y=np.concatenate(y)
        P=np.diag([1/prior_sigma**2,0.0]); mu=np.array([1.0+prior_off,0.5])
        Hd=X.T@X; H=Hd+P
        th=np.linalg.solve(H, X.T@Y+P@mu)
        B=np.linalg.inv(H)
        S=[xc.T@(yc-xc@th) for xc,yc in zip(x,y)]
        Hc=[xc.T@xc for xc in x]
        C=len(sizes)
        sb=np.mean(S,axis=0)
        tot=np.sum(S,axis=0)
        for name,D in (('mean',[s-sb for s in S]),('info',[s-Hc_@np.linalg.solve(Hd,tot) for s,Hc_ in zip(S,Hc)])):
            M=C/(C-1)*sum(np.outer(d,d) for d in D)
            V=B@M@B; Vp=B@P@B
            hw=np.sqrt(t*t*V[0,0]+1.96**2*Vp[0,0])
            res[name].append(hw)
        Vh=B@(Hd+P)@B
        res['hac'].append(1.96*np.sqrt(Vh[0,0]))
    return {k:np.median(v) for k,v in res.items()}
for sizes in ([500,500],[500,50],[500,500,50]):
  for off in (0.0, 0.1, 0.2):
    print(sizes, 'prior sigma 0.045 off',off, run(sizes,0.045,off,reps=400))
